// Lexer for the grammar's lexical section (grammar/quatcalc.ebnf); each function below opens with
// the rule it implements, and a test checks that those rules and the file's agree.
//
// A :command's arguments are raw words (":load my-file.qc"), which expression tokens cannot
// describe, so the lexer recognises a command line itself: a ':' that starts a statement. To know
// where a statement starts it follows bracket depth the way the parser does: a newline separates
// statements only outside brackets, and ';' always ends one.
#include "lang/lexer.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <memory>

namespace qc::lang {
namespace {

using diag::CodePoint;
using diag::decode;

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_word_character(char c) { return is_letter(c) || is_digit(c) || c == '_'; }

// Characters that would look like nothing, or like a space, inside quotes; they are shown by code
// point instead.
bool is_invisible(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0xA0) || c == 0xAD || (c >= 0x0300 && c <= 0x036F) || c == 0x1680 ||
         c == 0x180E || (c >= 0x2000 && c <= 0x200F) || (c >= 0x2028 && c <= 0x202F) || (c >= 0x205F && c <= 0x206F) ||
         c == 0x3000 || (c >= 0xFE00 && c <= 0xFE0F) || c == 0xFEFF || (c >= 0xFFF9 && c <= 0xFFFB) ||
         (c >= 0xE000 && c <= 0xF8FF) || c >= 0xE0000;
}

std::string code_point_name(char32_t c) {
  std::array<char, 16> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "U+%04X", static_cast<unsigned>(c));
  return buffer.data();
}

struct Spelling {
  std::string_view text;
  TokenKind kind;
};

// "==" before "=": the first spelling that matches is taken.
constexpr std::array<Spelling, 33> operators{{
    {"==", TokenKind::equal_equal},  {"!=", TokenKind::not_equal},  {"~=", TokenKind::tilde_equal},
    {".", TokenKind::period},        {"+", TokenKind::plus},        {"-", TokenKind::minus},
    {"−", TokenKind::minus},         {"*", TokenKind::star},        {"·", TokenKind::middle_dot},
    {"⋅", TokenKind::middle_dot},    {"/", TokenKind::slash},       {"×", TokenKind::cross},
    {"^", TokenKind::caret},         {"°", TokenKind::degree},      {"√", TokenKind::sqrt},
    {"∛", TokenKind::cube_root},     {"∜", TokenKind::fourth_root}, {"=", TokenKind::equals},
    {",", TokenKind::comma},         {";", TokenKind::semicolon},   {":", TokenKind::colon},
    {"(", TokenKind::left_paren},    {")", TokenKind::right_paren}, {"[", TokenKind::left_bracket},
    {"]", TokenKind::right_bracket}, {"⟨", TokenKind::left_angle},  {"⟩", TokenKind::right_angle},
    {"‖", TokenKind::double_bar},    {"|", TokenKind::double_bar},  {"<", TokenKind::left_angle},
    {">", TokenKind::right_angle},   {"\u0304", TokenKind::bar},    {"'", TokenKind::bar},
}};

constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";

class Lexer {
  friend std::size_t qc::lang::trailing_word_start(std::string_view text);  // the same name rules

 public:
  explicit Lexer(const diag::Source& source) : text_(source.text()) {}

  // Lexes up to and including the next token (a command line may give several) onto tokens();
  // false once end_of_input has been appended.
  bool step() {
    if (done_) return false;
    if (!started_) {
      started_ = true;
      if (text_.starts_with(byte_order_mark)) pos_ = byte_order_mark.size();
      line_length();
    }
    blank();
    if (pos_ < text_.size()) {
      token();
    } else {
      emit(TokenKind::end_of_input, pos_);
      done_ = true;
    }
    return true;
  }

  std::deque<Token>& tokens() { return tokens_; }

 private:
  void token() {
    // grammar: token ::= newline | number | string | identifier | superscript | command_line | operator
    const char c = text_[pos_];
    if (c == '\n' || rest().starts_with("\r\n")) return newline();
    if (is_digit(c) || (c == '.' && is_digit(at(pos_ + 1)))) return number();
    if (c == '"') return string();
    if (identifier_length() > 0) return identifier();
    if (superscript_ahead()) return superscript();
    if (c == ':' && statement_start_) return command_line();
    if (operator_token()) return;
    if (bad_byte()) return;
    unexpected_character();
  }

  void string() {
    // grammar: string ::= '"' { character - ( '"' | LF ) } '"'
    // A string is checked like the rest of the input: its first NUL byte or invalid UTF-8 byte is
    // the error, with the caret on that byte, and the rest of the string is skipped.
    const std::size_t begin = pos_++;
    std::size_t bad = std::string_view::npos;
    while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') {
      if (text_[pos_] == '\r' && at(pos_ + 1) == '\n') break;
      const std::uint32_t length = text_[pos_] == '\0' ? 0 : decode(text_, pos_).length;
      if (length == 0 && bad == std::string_view::npos) bad = pos_;
      pos_ += length == 0 ? 1 : length;
    }
    if (at(pos_) != '"') {
      // The statement ends with this line, as the message says, even inside brackets: the
      // parser is told so through the token, and the lexer stops counting the brackets.
      depth_ = 0;
      error(begin, "unterminated string: a '\"' is missing before the end of the line");
      tokens_.back().ends_statement = true;
      return;
    }
    ++pos_;
    if (bad != std::string_view::npos) return bad_byte_at(bad);
    emit(TokenKind::string, begin);
  }

  void newline() {
    // grammar: newline ::= [ CR ] LF
    const std::size_t begin = pos_;
    pos_ += text_[pos_] == '\r' ? 2 : 1;
    emit(TokenKind::newline, begin);
    line_length();
  }

  void number() {
    // grammar: number ::= digit { digit } [ '.' { digit } ] [ exponent ] | '.' digit { digit } [ exponent ]
    const std::size_t begin = pos_;
    skip_digits();
    if (at(pos_) == '.') {
      ++pos_;
      skip_digits();
    }
    pos_ += exponent(pos_);
    if (at(pos_) == '.') {
      // A second point ("1.2.3", "1e5.2") is a typo, not a number followed by something else.
      while (pos_ < text_.size() && (is_word_character(text_[pos_]) || text_[pos_] == '.')) ++pos_;
      return error(begin, "malformed number '" + std::string(text_.substr(begin, pos_ - begin)) + "'");
    }
    emit(TokenKind::number, begin);
  }

  std::size_t exponent(std::size_t begin) const {
    // grammar: exponent ::= ( 'e' | 'E' ) [ '+' | '-' ] digit { digit }
    // Only a complete exponent is taken, so "2eps" and "2e" are the number 2 and a name.
    if (at(begin) != 'e' && at(begin) != 'E') return 0;
    std::size_t end = begin + 1;
    if (at(end) == '+' || at(end) == '-') ++end;
    if (!is_digit(at(end))) return 0;
    while (is_digit(at(end))) ++end;
    return end - begin;
  }

  void identifier() {
    // grammar: identifier ::= name_start { name_start | digit | mark }
    // Names as the lecture writes them: θ, α, v̂ (v and a combining circumflex), q̌, x₁, aε. The
    // constants π and ε are names of one letter; ε inside a longer name (qε) is part of it.
    const std::size_t begin = pos_;
    pos_ += identifier_length();
    emit(TokenKind::identifier, begin);
  }

  // name_start: an ASCII letter, '_', a Greek letter or a precomposed Latin one (ť); mark: a combining mark (U+0300 to
  // U+036F) but the macron U+0304, which is the postfix conjugation (q̄ is conj(q), q̌̄ is conj(q̌)), or a subscript digit
  // or letter (U+2080 to U+209C).
  static bool is_greek(char32_t c) {
    return (c >= 0x391 && c <= 0x3A9 && c != 0x3A2) || (c >= 0x3B1 && c <= 0x3C9) || c == 0x3D1 || c == 0x3D5 ||
           c == 0x3F5;
  }
  // A precomposed Latin letter (U+00C0 to U+024F but × and ÷): the lecture's ť, as one character.
  static bool is_latin_letter(char32_t c) { return c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7; }
  static bool is_mark(char32_t c) {
    return (c >= 0x300 && c <= 0x36F && c != 0x304) || (c >= 0x2080 && c <= 0x2089) || (c >= 0x2090 && c <= 0x209C);
  }
  bool name_start(std::size_t at, std::uint32_t& length) const {
    const CodePoint c = decode(text_, at);
    length = c.length;
    return c.length > 0 && (is_letter(static_cast<char>(c.value < 0x80 ? c.value : 0)) || c.value == '_' ||
                            is_greek(c.value) || is_latin_letter(c.value));
  }

  std::size_t identifier_length() const {
    std::uint32_t length = 0;
    if (pos_ >= text_.size() || !name_start(pos_, length)) return 0;
    std::size_t end = pos_ + length;
    bool subscript = false;  // the last code point is a subscript digit: a letter after it starts a name
    while (end < text_.size()) {
      const CodePoint c = decode(text_, end);
      if (c.length == 0) break;
      const bool letter = name_start(end, length);
      if (letter && subscript) break;  // v₂u₃ is v₂ u₃, as the symbolic printer writes a product
      if (!(letter || (c.value < 0x80 && is_digit(static_cast<char>(c.value))) || is_mark(c.value))) break;
      subscript = c.value >= 0x2080 && c.value <= 0x2089;
      end += c.length;
    }
    return end - pos_;
  }

  void superscript() {
    // grammar: superscript ::= [ '⁻' | '⁺' ] superscript_digit { superscript_digit }
    // A power written as the lecture writes it: i², q⁻¹.
    const std::size_t begin = pos_;
    if (rest().starts_with("⁻") || rest().starts_with("⁺")) pos_ += 3;
    const std::size_t digits = pos_;
    while (superscript_digit(pos_) >= 0) pos_ += decode(text_, pos_).length;
    if (pos_ == digits) return error(begin, "a superscript sign needs superscript digits after it (q⁻¹)");
    emit(TokenKind::superscript, begin);
  }

  // The digit a superscript digit at `at` stands for, or -1.
  int superscript_digit(std::size_t at) const {
    const char32_t c = decode(text_, at).value;
    if (c == 0x2070) return 0;
    if (c == 0xB9) return 1;
    if (c == 0xB2) return 2;
    if (c == 0xB3) return 3;
    if (c >= 0x2074 && c <= 0x2079) return static_cast<int>(c - 0x2070);
    return -1;
  }
  bool superscript_ahead() const {
    return superscript_digit(pos_) >= 0 || rest().starts_with("⁻") || rest().starts_with("⁺");
  }

  bool operator_token() {
    // grammar: operator ::= '==' | '!=' | '~=' | '.' | '+' | '-' | '−' | '*' | '·' | '⋅' | '/' | '×' | '^' | '°' | '√' | '∛' | '∜' | '=' | ',' | ';' | ':' | '(' | ')' | '[' | ']' | '⟨' | '⟩' | '‖' | '|' | '<' | '>' | '̄' | "'"
    for (const Spelling& spelling : operators) {
      if (rest().starts_with(spelling.text)) {
        const std::size_t begin = pos_;
        pos_ += spelling.text.size();
        emit(spelling.kind, begin);
        return true;
      }
    }
    return false;
  }

  void command_line() {
    // grammar: command_line ::= ':' blank [ identifier ] { blank word }
    const std::size_t begin = pos_++;
    emit(TokenKind::colon, begin);
    blank();
    if (identifier_length() > 0) identifier();
    for (;;) {
      blank();
      if (pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == ';' || rest().starts_with("\r\n")) return;
      word();
    }
  }

  void word() {
    // grammar: word ::= word_character { word_character }
    const std::size_t begin = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ';' || c == '#' || c == '\0') break;
      const CodePoint next = decode(text_, pos_);
      if (next.length == 0) break;
      pos_ += next.length;
    }
    if (pos_ > begin) {
      emit(TokenKind::word, begin);
    } else if (!bad_byte()) {
      unexpected_character();  // a '\r' that does not end the line
    }
  }

  void blank() {
    // grammar: blank ::= { ' ' | TAB | comment }
    while (pos_ < text_.size()) {
      if (text_[pos_] == ' ' || text_[pos_] == '\t') {
        ++pos_;
      } else if (text_[pos_] == '#') {
        comment();
      } else {
        return;
      }
    }
  }

  void comment() {
    // grammar: comment ::= '#' { character - LF }
    // The "\r" of a "\r\n" is left to the newline token, and a comment is checked like the rest of
    // the input: its line is echoed in diagnostics.
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && !rest().starts_with("\r\n")) {
      if (!bad_byte()) pos_ += decode(text_, pos_).length;
    }
  }

  // Called at the start of every line. A line this long is generated data or a mistake, and every
  // diagnostic on it would echo it whole, so it is rejected whole, with an empty span at its start.
  void line_length() {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::size_t length = end - pos_;
    if (length > 0 && text_[end - 1] == '\r') --length;
    if (length <= max_line_bytes) return;
    error(pos_,
          "line too long (" + std::to_string(length) + " bytes; the limit is " + std::to_string(max_line_bytes) + ")");
    pos_ = end;
  }

  bool bad_byte() {
    if (text_[pos_] != '\0' && decode(text_, pos_).length > 0) return false;
    const std::size_t end = pos_ + 1;
    bad_byte_at(pos_);
    pos_ = end;
    return true;
  }

  // The error token for the NUL or invalid UTF-8 byte at `where`, spanning that byte.
  void bad_byte_at(std::size_t where) {
    std::string message = "NUL byte in input";
    if (text_[where] != '\0') {
      std::array<char, 8> hex{};
      std::snprintf(hex.data(), hex.size(), "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text_[where])));
      message = std::string("invalid UTF-8 byte ") + hex.data();
    }
    const std::size_t resume = pos_;
    pos_ = where + 1;
    error(where, std::move(message));
    pos_ = std::max(resume, pos_);
  }

  void unexpected_character() {
    const std::size_t begin = pos_;
    const CodePoint c = decode(text_, pos_);
    pos_ += c.length;
    std::string message = "unexpected character ";
    if (is_invisible(c.value)) {
      message += code_point_name(c.value);
    } else {
      // (appended piece by piece: g++ 12 warns falsely on "literal" + std::string temporaries)
      message += '\'';
      message.append(text_.substr(begin, c.length));
      message += '\'';
      // Non-ASCII look-alikes ('−' U+2212 for '-') can only be told apart by their code point.
      if (c.value >= 0x80) {
        message += " (";
        message += code_point_name(c.value);
        message += ')';
      }
    }
    error(begin, std::move(message));
  }

  // The token [begin, pos_).
  void emit(TokenKind kind, std::size_t begin, std::string message = {}) {
    const diag::Span span{static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(pos_)};
    tokens_.push_back({kind, span, text_.substr(begin, pos_ - begin), std::move(message)});
    track_statement_start(kind);
  }

  void error(std::size_t begin, std::string message) { emit(TokenKind::error, begin, std::move(message)); }

  void track_statement_start(TokenKind kind) {
    switch (kind) {
      case TokenKind::left_paren:
      case TokenKind::left_bracket:
      case TokenKind::left_angle: ++depth_; break;
      case TokenKind::right_paren:
      case TokenKind::right_bracket:
      case TokenKind::right_angle:
        if (depth_ > 0) --depth_;
        break;
      case TokenKind::semicolon: depth_ = 0; break;
      default: break;
    }
    statement_start_ = kind == TokenKind::semicolon || (kind == TokenKind::newline && depth_ == 0);
  }

  void skip_digits() {
    while (is_digit(at(pos_))) ++pos_;
  }
  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
  std::string_view rest() const { return text_.substr(pos_); }

  std::string_view text_;
  std::size_t pos_ = 0;
  // A deque: appending keeps references to earlier tokens valid while the parser holds them.
  std::deque<Token> tokens_;
  bool started_ = false;
  bool done_ = false;
  int depth_ = 0;
  bool statement_start_ = true;
};

}  // namespace

struct TokenStream::Impl {
  explicit Impl(const diag::Source& source) : lexer(source) {}
  Lexer lexer;
  std::size_t base = 0;  // the index of lexer.tokens().front()
};

TokenStream::TokenStream(const diag::Source& source) : impl_(std::make_unique<Impl>(source)) {}
TokenStream::~TokenStream() = default;

const Token& TokenStream::at(std::size_t i) {
  std::deque<Token>& tokens = impl_->lexer.tokens();
  while (i - impl_->base >= tokens.size()) {
    if (!impl_->lexer.step()) return tokens.back();  // past the end: end_of_input again
  }
  return tokens[i - impl_->base];
}

void TokenStream::discard_before(std::size_t i) {
  std::deque<Token>& tokens = impl_->lexer.tokens();
  while (impl_->base < i && !tokens.empty()) {
    tokens.pop_front();
    ++impl_->base;
  }
}

std::vector<Token> lex(const diag::Source& source) {
  TokenStream stream(source);
  std::vector<Token> out;
  for (std::size_t i = 0;; ++i) {
    out.push_back(stream.at(i));
    if (out.back().kind == TokenKind::end_of_input) return out;
  }
}

std::size_t trailing_word_start(std::string_view text) {
  // forward, code point by code point: a byte that is no character (a torn one) ends a word too
  std::size_t start = 0;
  for (std::size_t at = 0; at < text.size();) {
    const CodePoint c = decode(text, at);
    const bool word = c.length > 0 && ((c.value < 0x80 && (is_word_character(static_cast<char>(c.value)) ||
                                                           c.value == ':')) ||
                                       Lexer::is_greek(c.value) || Lexer::is_mark(c.value));
    at += c.length > 0 ? c.length : 1;
    if (!word) start = at;
  }
  return start;
}

}  // namespace qc::lang
