// Recursive descent over the lexer's tokens, one function per rule of grammar/quatcalc.ebnf, each
// opening with its rule (a test checks the two agree). Operator precedence is the chain of rules
// from `sum` down to `primary`.
//
// An error is thrown from where it is found up to the statement being parsed, which becomes an
// Invalid statement; parsing resumes after the next ';' or the next newline outside brackets
// (Crafting Interpreters' synchronisation), so each statement gets at most one diagnostic.
// Newlines inside brackets are skipped as whitespace by peek(), which is why the parser, not the
// lexer, decides whether a newline ends a statement.
#include "lang/parser.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "lang/greek.hpp"
#include "lang/lexer.hpp"

namespace qc::lang {
namespace {

struct SyntaxError {
  diag::Diagnostic diagnostic;
  bool incomplete;  // found the end of input inside an open bracket
};

// An expression under construction and its height, which the parser bounds (max_height).
struct Parsed {
  ExprPtr expr;
  int height;
};

bool is_opener(TokenKind kind) {
  return kind == TokenKind::left_paren || kind == TokenKind::left_bracket || kind == TokenKind::left_angle;
}
bool is_closer(TokenKind kind) {
  return kind == TokenKind::right_paren || kind == TokenKind::right_bracket || kind == TokenKind::right_angle;
}
bool is_root(TokenKind kind) {
  return kind == TokenKind::sqrt || kind == TokenKind::cube_root || kind == TokenKind::fourth_root;
}

// Tokens that must be followed by an operand; a missing one is reported as "after 'op'".
bool wants_operand(TokenKind kind) {
  switch (kind) {
    case TokenKind::plus:
    case TokenKind::minus:
    case TokenKind::star:
    case TokenKind::middle_dot:
    case TokenKind::slash:
    case TokenKind::cross:
    case TokenKind::caret:
    case TokenKind::sqrt:
    case TokenKind::cube_root:
    case TokenKind::fourth_root:
    case TokenKind::equals:
    case TokenKind::equal_equal:
    case TokenKind::not_equal:
    case TokenKind::tilde_equal:
    case TokenKind::comma: return true;
    default: return false;
  }
}

std::optional<BinaryOp> multiplicative(TokenKind kind) {
  switch (kind) {
    case TokenKind::star:
    case TokenKind::middle_dot: return BinaryOp::mul;
    case TokenKind::slash: return BinaryOp::div;
    case TokenKind::cross: return BinaryOp::cross;
    default: return std::nullopt;
  }
}

// How a token is named in a message: by what the user wrote, never by its kind.
std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::number: return "number '" + std::string(token.text) + "'";
    case TokenKind::identifier: return "name '" + std::string(token.text) + "'";
    case TokenKind::string: return "string " + std::string(token.text);
    case TokenKind::newline: return "end of line";
    case TokenKind::end_of_input: return "end of input";
    default: return "'" + std::string(token.text) + "'";
  }
}

std::optional<BinaryOp> comparison_op(TokenKind kind) {
  switch (kind) {
    case TokenKind::equal_equal: return BinaryOp::eq;
    case TokenKind::not_equal: return BinaryOp::ne;
    case TokenKind::tilde_equal: return BinaryOp::same_rotation;
    default: return std::nullopt;
  }
}

diag::Span join(diag::Span first, diag::Span last) { return {first.begin, last.end}; }

class Parser {
 public:
  explicit Parser(const diag::Source& source) : source_(source), tokens_(source) {}

  // Hands each statement to `each` as soon as it is parsed, so that a script runs while it is
  // read and its statements' trees are freed as it goes; stops early when `each` returns false.
  // Returns whether the input ended inside an open bracket.
  bool program(const std::function<bool(Stmt&)>& each) {
    // grammar: program ::= [ statement ] { separator [ statement ] }
    bool incomplete = false;
    while (tokens_.at(pos_).kind != TokenKind::end_of_input) {
      if (separator()) continue;
      Stmt stmt = statement_or_invalid(incomplete);
      tokens_.discard_before(pos_);
      if (!each(stmt)) break;
    }
    return incomplete;
  }

 private:
  // Counts one level of nesting for as long as it lives.
  class Nesting {
   public:
    Nesting(Parser& parser, const Token& at) : parser_(parser) {
      if (parser_.nesting_ == max_nesting) {
        parser_.fail(at.span, "expression nested too deeply (limit " + std::to_string(max_nesting) + ")");
      }
      ++parser_.nesting_;
    }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    ~Nesting() { --parser_.nesting_; }

   private:
    Parser& parser_;
  };

  bool separator() {
    // grammar: separator ::= ';' | newline
    const TokenKind kind = tokens_.at(pos_).kind;
    if (kind != TokenKind::semicolon && kind != TokenKind::newline) return false;
    ++pos_;
    return true;
  }

  Stmt statement_or_invalid(bool& incomplete) {
    const std::size_t first = pos_;
    statement_first_ = first;
    depth_ = 0;
    norms_ = 0;
    previous_ = nullptr;
    try {
      Stmt stmt = statement();
      end_of_statement();
      return stmt;
    } catch (SyntaxError& error) {
      incomplete = error.incomplete;
      synchronize();
      std::uint32_t end = error.diagnostic.span.end;
      if (previous_ != nullptr) end = std::max(end, previous_->span.end);
      return {{tokens_.at(first).span.begin, end}, Invalid{std::move(error.diagnostic)}};
    }
  }

  Stmt statement() {
    // grammar: statement ::= command | sym_declaration | function_def | assignment | expression
    // The lexer has made a ':' at the start of a statement a command's, with words after it.
    const Token& first = peek();
    if (first.kind == TokenKind::colon) return command();
    // `sym` followed by a name (two names side by side are nothing else): `sym = 2` is still an
    // assignment and sym(x) a call
    if (first.kind == TokenKind::identifier && first.text == "sym" &&
        tokens_.at(pos_ + 1).kind == TokenKind::identifier)
      return sym_declaration();
    if (first.kind == TokenKind::identifier) {
      if (function_def_ahead()) return function_def();
      if (tokens_.at(pos_ + 1).kind == TokenKind::equals) return assignment();
    }
    Parsed expr = expression();
    const diag::Span span = expr.expr->span;
    return {span, ExprStmt{std::move(expr.expr)}};
  }

  Stmt command() {
    // grammar: command ::= ':' identifier { word }
    const Token& colon = advance();
    const Token& name = peek();
    if (name.kind != TokenKind::identifier) expected("a command name after ':'", name);
    advance();
    Command command{std::string(name.text), name.span, {}, {}};
    while (peek().kind == TokenKind::word) {
      const Token& word = advance();
      command.args.emplace_back(word.text);
      command.arg_spans.push_back(word.span);
    }
    return {join(colon.span, previous_->span), std::move(command)};
  }

  Stmt sym_declaration() {
    // grammar: sym_declaration ::= 'sym' identifier { identifier } [ ':' identifier ]
    const Token& keyword = advance();
    SymDecl decl;
    while (peek().kind == TokenKind::identifier) {
      const Token& name = advance();
      decl.names.push_back(canonical_name(name.text));
      decl.name_spans.push_back(name.span);
    }
    if (peek().kind == TokenKind::colon) {
      advance();
      const Token& kind = peek();
      if (kind.kind != TokenKind::identifier) expected("a kind after ':' (vector, quaternion or dual)", kind);
      advance();
      decl.kind = std::string(kind.text);
      decl.kind_span = kind.span;
    }
    return {join(keyword.span, previous_->span), std::move(decl)};
  }

  // Whether the statement is a name, '(', parameter names, ')' and '=': f(x) alone is a call, so
  // the choice needs this look past the parameters before anything is parsed.
  bool function_def_ahead() {
    std::size_t i = pos_ + 1;
    const auto next = [&] {
      ++i;
      while (tokens_.at(i).kind == TokenKind::newline) ++i;  // inside the parentheses
    };
    if (tokens_.at(i).kind != TokenKind::left_paren) return false;
    next();
    if (tokens_.at(i).kind == TokenKind::identifier) {
      for (;;) {
        next();
        if (tokens_.at(i).kind != TokenKind::comma) break;
        next();
        if (tokens_.at(i).kind != TokenKind::identifier) return false;
      }
    }
    return tokens_.at(i).kind == TokenKind::right_paren && tokens_.at(i + 1).kind == TokenKind::equals;
  }

  Stmt function_def() {
    // grammar: function_def ::= identifier '(' [ identifier { ',' identifier } ] ')' '=' expression
    // function_def_ahead() has checked the tokens up to '='.
    const Token& name = advance();
    advance();
    FunctionDef def{std::string(name.text), name.span, {}, {}, nullptr};
    while (peek().kind != TokenKind::right_paren) {
      const Token& param = advance();
      if (std::find(def.params.begin(), def.params.end(), canonical_name(param.text)) != def.params.end()) {
        fail(param.span, "duplicate parameter '" + std::string(param.text) + "'");
      }
      def.params.push_back(canonical_name(param.text));
      def.param_spans.push_back(param.span);
      if (peek().kind == TokenKind::comma) advance();
    }
    advance();
    advance();
    def.body = expression().expr;
    const diag::Span span = join(name.span, def.body->span);
    return {span, std::move(def)};
  }

  Stmt assignment() {
    // grammar: assignment ::= identifier '=' expression
    const Token& name = advance();
    advance();
    ExprPtr value = expression().expr;
    const diag::Span span = join(name.span, value->span);
    return {span, Assign{canonical_name(name.text), name.span, std::move(value)}};
  }

  void end_of_statement() {
    const Token& next = peek();
    switch (next.kind) {
      case TokenKind::semicolon:
      case TokenKind::newline:
      case TokenKind::end_of_input: return;
      case TokenKind::right_paren:
      case TokenKind::right_bracket: fail(next.span, "unexpected '" + std::string(next.text) + "'");
      case TokenKind::equals:
        fail(next.span, "unexpected '=': only a name or a function head f(x, ...) can be assigned");
      default: expected("an operator or end of statement", next, command_hint());
    }
  }

  // "help rot", "quit now": a :command typed without its ':'.
  std::string_view command_hint() {
    const Token& first = tokens_.at(statement_first_);
    const bool command_word =
        first.kind == TokenKind::identifier && (first.text == "help" || first.text == "quit" || first.text == "exit");
    return command_word ? "; commands start with ':' (:help, :quit)" : "";
  }

  // Skips the rest of a failed statement, up to ';', a newline outside brackets or the end.
  void synchronize() {
    for (;; ++pos_) {
      const Token& token = tokens_.at(pos_);
      if (token.kind == TokenKind::end_of_input || token.kind == TokenKind::semicolon) return;
      if (token.kind == TokenKind::newline) {
        if (depth_ == 0) return;
        continue;
      }
      if (is_opener(token.kind)) {
        ++depth_;
      } else if (is_closer(token.kind) && depth_ > 0) {
        --depth_;
      }
      previous_ = &token;
    }
  }

  Parsed expression() {
    // grammar: expression ::= comparison
    return comparison();
  }

  Parsed comparison() {
    // grammar: comparison ::= sum [ ( '==' | '!=' | '~=' ) sum ]
    // Not associative: a == b == c would compare a truth value with c.
    Parsed lhs = sum();
    const Token& op = peek();
    const std::optional<BinaryOp> kind = comparison_op(op.kind);
    if (!kind) return lhs;
    advance();
    Parsed rhs = sum();
    const Token& next = peek();
    if (comparison_op(next.kind)) {
      fail(next.span, "comparisons do not chain: '" + std::string(next.text) + "' after '" + std::string(op.text) +
                          "' needs parentheses");
    }
    return binary(*kind, std::move(lhs), std::move(rhs), op);
  }

  Parsed sum() {
    // grammar: sum ::= term { ( '+' | '-' ) term }
    Parsed lhs = term();
    for (;;) {
      const Token& op = peek();
      if (op.kind != TokenKind::plus && op.kind != TokenKind::minus) return lhs;
      advance();
      Parsed rhs = term();
      lhs = binary(op.kind == TokenKind::plus ? BinaryOp::add : BinaryOp::sub, std::move(lhs), std::move(rhs), op);
    }
  }

  Parsed term() {
    // grammar: term ::= unary { ( '*' | '·' | '/' | '×' ) unary | implicit_factor }
    Parsed lhs = unary();
    for (;;) {
      const Token& next = peek();
      if (const std::optional<BinaryOp> op = multiplicative(next.kind)) {
        advance();
        Parsed rhs = unary();
        lhs = binary(*op, std::move(lhs), std::move(rhs), next);
      } else if (implicit_factor_ahead()) {
        Parsed rhs = implicit_factor();
        lhs = binary(BinaryOp::mul, std::move(lhs), std::move(rhs), next, true);
      } else {
        return lhs;
      }
    }
  }

  // Implicit multiplication. After a number literal: a name, a root sign or '(' ("2i", "3√2",
  // "2(1+i)"); after π a root sign ("π√2", as quatcalc prints it). After an operand that a name,
  // a closing bracket, a superscript or a conjugation ends ("q x", "a₁ i", "x² y", "(a, v)(b, u)",
  // "q̄ x"): a name, a root sign, an opening '(' or '⟨', or a '‖' outside a norm — the lecture's
  // q x q⁻¹ and a₀ + a₁ i. A name directly before '(' was taken as a call, and a name before '['
  // is left to indexing. Two numbers side by side, a number after a name ("x 2"), anything after
  // '°', and anything across a line break inside brackets stay errors, so a missing operator is
  // never read as a product where it could mean something else.
  bool implicit_factor_ahead() {
    const TokenKind next = peek().kind;  // first: past a newline inside brackets, which `before` then is
    const Token& before = tokens_.at(pos_ - 1);
    if (before.kind == TokenKind::number)
      return next == TokenKind::identifier || is_root(next) || next == TokenKind::left_paren;
    if (before.kind == TokenKind::identifier && (before.text == "π" || before.text == "pi") && is_root(next))
      return true;
    return ends_operand(before) && starts_juxtaposed(next, before.kind);
  }

  // A token after which an operand is complete: a name, a closing bracket or '‖', a superscript
  // power or a conjugation.
  static bool ends_operand(const Token& token) {
    return token.kind == TokenKind::identifier || is_closer(token.kind) || token.kind == TokenKind::double_bar ||
           token.kind == TokenKind::superscript || token.kind == TokenKind::bar;
  }

  // A token that can open the second factor of a product written without an operator. After a
  // closing bracket an opening '[' too ((a, v)[1, 0, 0]); a '‖' opens a norm only outside one.
  bool starts_juxtaposed(TokenKind next, TokenKind before) const {
    if (next == TokenKind::identifier || is_root(next) || next == TokenKind::left_paren ||
        next == TokenKind::left_angle)
      return true;
    if (next == TokenKind::left_bracket) return is_closer(before) || before == TokenKind::double_bar;
    return next == TokenKind::double_bar && norms_ == 0;
  }

  Parsed implicit_factor() {
    // grammar: implicit_factor ::= power
    return power();
  }

  Parsed unary() {
    // grammar: unary ::= ( '-' | '+' ) unary | power
    const Token& op = peek();
    if (op.kind != TokenKind::minus && op.kind != TokenKind::plus) return power();
    advance();
    const Nesting nesting(*this, op);
    Parsed operand = unary();
    const diag::Span span = join(op.span, operand.expr->span);
    const UnaryOp kind = op.kind == TokenKind::minus ? UnaryOp::neg : UnaryOp::plus;
    return make(span, Unary{kind, std::move(operand.expr)}, operand.height, op);
  }

  Parsed power() {
    // grammar: power ::= postfix [ '^' unary ]
    Parsed base = postfix();
    const Token& op = peek();
    if (op.kind != TokenKind::caret) return base;
    advance();
    const Nesting nesting(*this, op);
    Parsed exponent = unary();
    return binary(BinaryOp::pow, std::move(base), std::move(exponent), op);
  }

  Parsed postfix() {
    // grammar: postfix ::= prefix { '°' }
    Parsed operand = prefix();
    while (peek().kind == TokenKind::degree) {
      const Token& op = advance();
      const diag::Span span = join(operand.expr->span, op.span);
      operand = make(span, Unary{UnaryOp::degree, std::move(operand.expr)}, operand.height, op);
    }
    return operand;
  }

  Parsed prefix() {
    // grammar: prefix ::= ( '√' | '∛' | '∜' ) prefix | member
    const Token& op = peek();
    if (!is_root(op.kind)) return member();
    advance();
    const Nesting nesting(*this, op);
    Parsed operand = prefix();
    const diag::Span span = join(op.span, operand.expr->span);
    const UnaryOp kind = op.kind == TokenKind::sqrt        ? UnaryOp::sqrt
                         : op.kind == TokenKind::cube_root ? UnaryOp::cube_root
                                                           : UnaryOp::fourth_root;
    return make(span, Unary{kind, std::move(operand.expr)}, operand.height, op);
  }

  Parsed member() {
    // grammar: member ::= primary { '.' identifier | superscript | conjugate }
    Parsed object = primary();
    for (;;) {
      if (peek().kind == TokenKind::superscript) {
        object = superscript_power(std::move(object));
        continue;
      }
      if (peek().kind == TokenKind::bar) {
        object = conjugate(std::move(object));
        continue;
      }
      if (peek().kind != TokenKind::period) return object;
      advance();
      const Token& name = peek();
      if (name.kind != TokenKind::identifier) expected("a component name after '.' (x, y, z, w or a field)", name);
      advance();
      const diag::Span span = join(object.expr->span, name.span);
      object = make(span, Member{std::move(object.expr), std::string(name.text), name.span}, object.height, name);
    }
  }

  Parsed conjugate(Parsed operand) {
    // grammar: conjugate ::= '̄' | "'"
    // q̄ and q̌̄ as the lecture writes them (a combining macron after the operand), q' in ASCII: a call
    // of conj, which conjugates in the sense of the value's kind (the combined conjugate of a dual
    // quaternion).
    const Token& op = advance();
    Call call{"conj", op.span, {}, {}};
    call.args.push_back(std::move(operand.expr));
    const diag::Span span = join(call.args.front()->span, op.span);
    return make(span, std::move(call), operand.height, op);
  }

  // x² is x^2 and q⁻¹ is q^-1, the exponent a number literal spelt in ASCII digits.
  Parsed superscript_power(Parsed base) {
    const Token& op = advance();
    std::string digits;
    bool negative = false;
    for (std::size_t i = 0; i < op.text.size();) {
      const std::string_view rest = op.text.substr(i);
      static constexpr std::string_view spellings[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
      if (rest.starts_with("⁻") || rest.starts_with("⁺")) {
        negative = rest.starts_with("⁻");
        i += 3;
        continue;
      }
      for (int d = 0; d < 10; ++d)
        if (rest.starts_with(spellings[d])) {
          digits += static_cast<char>('0' + d);
          i += spellings[d].size();
          break;
        }
    }
    Parsed exponent = make(op.span, NumberLit{digits}, 0, op);
    if (negative) exponent = make(op.span, Unary{UnaryOp::neg, std::move(exponent.expr)}, exponent.height, op);
    return binary(BinaryOp::pow, std::move(base), std::move(exponent), op);
  }

  Parsed primary() {
    // grammar: primary ::= number | string | call | identifier | group | bracket | norm | inner
    const Token& token = peek();
    switch (token.kind) {
      case TokenKind::number: advance(); return make(token.span, NumberLit{std::string(token.text)}, 0, token);
      case TokenKind::string:
        advance();
        return make(token.span, StringLit{std::string(token.text.substr(1, token.text.size() - 2))}, 0, token);
      case TokenKind::identifier:
        if (tokens_.at(pos_ + 1).kind == TokenKind::left_paren) return call();
        advance();
        return make(token.span, Name{canonical_name(token.text)}, 0, token);
      case TokenKind::left_paren: return group();
      case TokenKind::left_bracket: return bracket();
      case TokenKind::double_bar: return norm();
      case TokenKind::left_angle: return inner();
      default: missing_operand(token);
    }
  }

  Parsed norm() {
    // grammar: norm ::= '‖' expression '‖'
    // The lecture's ‖q‖, a call of norm.
    const Token& open = advance();
    const Nesting nesting(*this, open);
    ++norms_;
    Parsed operand = expression();
    --norms_;
    const Token& close = peek();
    if (close.kind != TokenKind::double_bar) {
      const diag::Location at = source_.locate(open.span.begin);
      expected("'‖' to close '‖' at " + std::to_string(at.line) + ':' + std::to_string(at.column), close);
    }
    advance();
    Call call{"norm", open.span, {}, {}};
    call.args.push_back(std::move(operand.expr));
    return make(join(open.span, close.span), std::move(call), operand.height, close);
  }

  Parsed inner() {
    // grammar: inner ::= '⟨' expression ',' expression '⟩'
    // The lecture's ⟨v, u⟩, a call of dot.
    const Token& open = advance();
    const Nesting nesting(*this, open);
    Call call{"dot", open.span, {}, {}};
    int height = 0;
    const Token& close = items(open, call.args, height);
    if (call.args.size() != 2)
      fail(join(open.span, close.span),
           "⟨x, y⟩ is the inner product of two operands, got " + std::to_string(call.args.size()));
    return make(join(open.span, close.span), std::move(call), height, close);
  }

  Parsed call() {
    // grammar: call ::= identifier '(' [ argument { ',' argument } ] ')'
    const Token& callee = advance();
    const Token& open = advance();
    const Nesting nesting(*this, open);
    Call call{std::string(callee.text), callee.span, {}, {}};
    int height = 0;
    if (peek().kind == TokenKind::right_paren) {
      const Token& close = advance();
      return make(join(callee.span, close.span), std::move(call), height, close);
    }
    const int norms = std::exchange(norms_, 0);  // a '‖' inside the parentheses opens a norm of its own
    for (;;) {
      argument(call, height);
      const Token& next = peek();
      if (next.kind == TokenKind::comma) {
        advance();
      } else if (next.kind == TokenKind::right_paren) {
        norms_ = norms;
        const Token& close = advance();
        return make(join(callee.span, close.span), std::move(call), height, close);
      } else {
        const diag::Location at = source_.locate(open.span.begin);
        expected("')' to close '(' at " + std::to_string(at.line) + ':' + std::to_string(at.column), next);
      }
    }
  }

  void argument(Call& call, int& height) {
    // grammar: argument ::= [ identifier '=' ] expression
    // name = value, as subs(e, a = 1/2) takes its bindings; '==' is a comparison, as ever.
    if (peek().kind == TokenKind::identifier && tokens_.at(pos_ + 1).kind == TokenKind::equals) {
      const Token& name = advance();
      advance();
      call.bound.push_back(call.args.size());
      call.args.push_back(make(name.span, Name{canonical_name(name.text)}, 0, name).expr);
    }
    Parsed item = expression();
    height = std::max(height, item.height);
    call.args.push_back(std::move(item.expr));
  }

  Parsed group() {
    // grammar: group ::= '(' expression { ',' expression } ')'
    // One item is that expression in parentheses, taking their span; two or more make a tuple.
    const Token& open = advance();
    const Nesting nesting(*this, open);
    std::vector<ExprPtr> list;
    int height = 0;
    const Token& close = items(open, list, height);
    const diag::Span span = join(open.span, close.span);
    if (list.size() == 1) {
      list.front()->span = span;
      return {std::move(list.front()), height};
    }
    return make(span, Tuple{std::move(list)}, height, close);
  }

  Parsed bracket() {
    // grammar: bracket ::= '[' expression { ',' expression } ']'
    const Token& open = advance();
    const Nesting nesting(*this, open);
    std::vector<ExprPtr> list;
    int height = 0;
    const Token& close = items(open, list, height);
    return make(join(open.span, close.span), Bracket{std::move(list)}, height, close);
  }

  // expression { ',' expression } up to the closer of `open`, which it consumes and returns;
  // `height` becomes the tallest item's.
  const Token& items(const Token& open, std::vector<ExprPtr>& list, int& height) {
    const TokenKind closer = open.kind == TokenKind::left_paren     ? TokenKind::right_paren
                             : open.kind == TokenKind::left_bracket ? TokenKind::right_bracket
                                                                    : TokenKind::right_angle;
    const int norms = std::exchange(norms_, 0);  // a '‖' inside brackets opens a norm of its own
    for (;;) {
      Parsed item = expression();
      height = std::max(height, item.height);
      list.push_back(std::move(item.expr));
      const Token& next = peek();
      if (next.kind == TokenKind::comma) {
        advance();
      } else if (next.kind == closer) {
        norms_ = norms;
        return advance();
      } else {
        const diag::Location at = source_.locate(open.span.begin);
        const char* spelt = closer == TokenKind::right_paren     ? "')'"
                            : closer == TokenKind::right_bracket ? "']'"
                                                                 : "'⟩'";
        expected(std::string(spelt) + " to close '" + std::string(open.text) + "' at " + std::to_string(at.line) + ':' +
                     std::to_string(at.column),
                 next);
      }
    }
  }

  [[noreturn]] void missing_operand(const Token& found) {
    if (previous_ != nullptr && wants_operand(previous_->kind)) {
      const bool signed_root =
          is_root(previous_->kind) && (found.kind == TokenKind::minus || found.kind == TokenKind::plus);
      expected("an expression after '" + std::string(previous_->text) + "'", found,
               signed_root ? " (put a signed operand in parentheses: √(-x))" : "");
    }
    if (is_closer(found.kind) && depth_ == 0) fail(found.span, "unexpected '" + std::string(found.text) + "'");
    expected("an expression", found);
  }

  // A node over children whose tallest has `child_height`; `at` is the token blamed if it is too tall.
  Parsed make(diag::Span span, Expr::Node node, int child_height, const Token& at) {
    if (child_height >= max_height) {
      fail(at.span, "expression too complex (more than " + std::to_string(max_height) + " nested operations)");
    }
    return {std::make_unique<Expr>(Expr{span, std::move(node)}), child_height + 1};
  }

  Parsed binary(BinaryOp op, Parsed lhs, Parsed rhs, const Token& at, bool implicit = false) {
    const diag::Span span = join(lhs.expr->span, rhs.expr->span);
    const int height = std::max(lhs.height, rhs.height);
    return make(span, Binary{op, std::move(lhs.expr), std::move(rhs.expr), implicit}, height, at);
  }

  // Whether the statement so far ends in an operator that wants an operand ("1 +", "x ="): the
  // statement goes on past a line break, as inside a bracket.
  bool continues() const { return previous_ != nullptr && wants_operand(previous_->kind); }

  // The current token; inside brackets and after an operator a newline is whitespace and is stepped
  // over. An error token becomes the statement's diagnostic here, so every lexer error is reported
  // where it stands.
  const Token& peek() {
    while ((depth_ > 0 || continues()) && tokens_.at(pos_).kind == TokenKind::newline) ++pos_;
    const Token& token = tokens_.at(pos_);
    if (token.kind == TokenKind::error) {
      if (token.ends_statement) depth_ = 0;
      fail(token.span, token.message);
    }
    return token;
  }

  const Token& advance() {
    const Token& token = peek();
    if (is_opener(token.kind)) {
      ++depth_;
    } else if (is_closer(token.kind) && depth_ > 0) {
      --depth_;
    }
    previous_ = &token;
    if (token.kind != TokenKind::end_of_input) ++pos_;
    return token;
  }

  // "expected WHAT, found TOKEN"; at a line end or the end of input the span is empty, there.
  [[noreturn]] void expected(const std::string& what, const Token& found, std::string_view hint = {}) {
    const bool at_end = found.kind == TokenKind::newline || found.kind == TokenKind::end_of_input;
    const diag::Span span = at_end ? diag::Span{found.span.begin, found.span.begin} : found.span;
    throw SyntaxError{
        {diag::Severity::error, span, "expected " + what + ", found " + describe(found) + std::string(hint)},
        found.kind == TokenKind::end_of_input && (depth_ > 0 || continues())};
  }

  [[noreturn]] void fail(diag::Span span, std::string message) {
    throw SyntaxError{{diag::Severity::error, span, std::move(message)}, false};
  }

  const diag::Source& source_;
  TokenStream tokens_;
  std::size_t pos_ = 0;
  std::size_t statement_first_ = 0;  // the current statement's first token
  int depth_ = 0;                    // brackets open in the current statement
  int nesting_ = 0;                  // see max_nesting
  int norms_ = 0;                    // norms ‖…‖ open around the expression being parsed
  const Token* previous_ = nullptr;  // the last token the current statement consumed
};

}  // namespace

ParseResult parse(const diag::Source& source) {
  ParseResult result;
  result.incomplete = Parser(source).program([&](Stmt& stmt) {
    result.statements.push_back(std::move(stmt));
    return true;
  });
  return result;
}

bool parse_each(const diag::Source& source, const std::function<bool(Stmt&)>& each) {
  return Parser(source).program(each);
}

}  // namespace qc::lang
