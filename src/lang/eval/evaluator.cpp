// Expression evaluation: literals become exact numbers here (the parser keeps them as text),
// names resolve to parameters, variables, then constants; tuples take their meaning from the
// kinds of their items.
#include "lang/eval/evaluator.hpp"

#include <sys/resource.h>

#include <algorithm>

#include "algebra/op_counts.hpp"
#include "lang/eval/builtins.hpp"
#include "lang/eval/steps.hpp"
#include "lang/eval/teaching.hpp"

namespace qc::lang {

namespace {

constexpr int k_max_call_depth = 100;
constexpr std::size_t k_max_notes = 3;  // "called here" notes of one error

const char* k_tuple_forms =
    "a tuple is (a, v) with a scalar and a vector (0 for the zero vector), (x, y, z), (w, x, y, z), (a, v, aε, vε), "
    "(q, qε) with two quaternions, or eight scalars";

// What a newcomer types for a command without its ':' (Python's REPL answers `exit` the same way).
bool is_command_word(const std::string& name) { return name == "help" || name == "quit" || name == "exit"; }
const char* k_command_hint = "; commands start with ':' (:help, :quit)";

// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours each cost 1, so "cso" is one step from "cos".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string suggest(const Session& session, const std::string& name, bool functions) {
  std::vector<std::string> candidates;
  if (functions) {
    for (const auto& b : builtins()) candidates.emplace_back(b.name);
    for (const auto& [n, f] : session.functions) candidates.push_back(n);
  } else {
    for (const auto& c : constants()) candidates.emplace_back(c.name);
    for (const auto& [n, v] : session.variables) candidates.push_back(n);
    candidates.emplace_back("ans");
  }
  std::string best;
  std::size_t best_distance = name.size() <= 3 ? 1 : 2;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(name, c);
    if (d <= best_distance && (best.empty() || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

Evaluator::Evaluator(Session& session, std::shared_ptr<const diag::Source> source)
    : session_(session), source_(std::move(source)) {}

void Evaluator::fail(diag::Span span, std::string message) const { throw EvalError{source_, span, std::move(message)}; }

Value Evaluator::evaluate(const Expr& expr) {
  budget_->stack_base = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
  return eval_marked(expr);
}

namespace {

// Bytes of stack evaluation may use: half the soft limit on the stack's size (the rest is for
// what runs below the deepest node, Calcium's own recursion included, and what ran before).
std::uintptr_t stack_allowance() {
  static const std::uintptr_t allowance = [] {
    constexpr rlim_t fallback = 8u << 20, ceiling = 1u << 30, wanted = 64u << 20;
    rlimit limit{};
    // The main thread's stack grows up to the soft limit as it is when a page is touched: raise
    // a soft limit below 64 MiB (the usual 8 MiB holds about 950 levels of 4 KB) as far as the
    // hard limit allows, so that the depth limit, not the stack, decides for ordinary programs.
    if (getrlimit(RLIMIT_STACK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < wanted) {
      rlimit raised = limit;
      raised.rlim_cur = limit.rlim_max == RLIM_INFINITY ? wanted : std::min(wanted, limit.rlim_max);
      if (raised.rlim_cur > limit.rlim_cur && setrlimit(RLIMIT_STACK, &raised) == 0) limit = raised;
    }
    rlim_t size = getrlimit(RLIMIT_STACK, &limit) == 0 ? limit.rlim_cur : fallback;
    if (size == RLIM_INFINITY || size > ceiling) size = size == RLIM_INFINITY ? fallback : ceiling;
    return static_cast<std::uintptr_t>(size / 2);
  }();
  return allowance;
}

// Counts one level of evaluation depth for as long as it lives.
class Deeper {
 public:
  explicit Deeper(int& depth) : depth_(++depth) {}
  ~Deeper() { --depth_; }
  Deeper(const Deeper&) = delete;
  Deeper& operator=(const Deeper&) = delete;

 private:
  int& depth_;
};

}  // namespace

Value Evaluator::eval(const Expr& expr) { return decay(eval_marked(expr)); }

void Evaluator::check_interrupt(const Expr& expr) const {
  if (interrupted(session_)) throw EvalError{source_, expr.span, "interrupted", true, true};
}

Value Evaluator::eval_marked(const Expr& expr) {
  check_interrupt(expr);
  const Deeper deeper(budget_->depth);
  spend(expr);
  try {
    // Checked again once the node's operation is done: a SIGINT that came during one long
    // operation (a power, a product of symbolic matrices) stops the statement there, before its
    // value is used or kept.
    Value v = std::visit(
        [&](const auto& node) -> Value {
          using T = std::decay_t<decltype(node)>;
          if constexpr (std::is_same_v<T, NumberLit>) {
            if (session_.settings.approximate) return Number::parse_double(session_.context, node.text);
            return Number::parse_decimal(session_.context, node.text);
          } else if constexpr (std::is_same_v<T, StringLit>) {
            return Text{node.text};
          } else if constexpr (std::is_same_v<T, Name>) {
            return eval_name(expr, node);
          } else if constexpr (std::is_same_v<T, Unary>) {
            return eval_unary(expr, node);
          } else if constexpr (std::is_same_v<T, Binary>) {
            return eval_binary(expr, node);
          } else if constexpr (std::is_same_v<T, Call>) {
            return eval_call(expr, node);
          } else if constexpr (std::is_same_v<T, Member>) {
            return eval_member(expr, node);
          } else if constexpr (std::is_same_v<T, Tuple>) {
            return eval_tuple(expr, node);
          } else {
            return eval_bracket(expr, node);
          }
        },
        expr.node);
    check_interrupt(expr);
    return v;
  } catch (const number::NumberError& e) {
    fail(expr.span, e.what());
  } catch (const TypeError& e) {
    fail(expr.span, e.what());
  }
}

void Evaluator::spend(const Expr& expr) {
  const auto limit = [&](std::string message) {
    throw EvalError{source_, expr.span, std::move(message), false, true};
  };
  const EvalLimits& limits = session_.limits;
  if (++budget_->steps > limits.max_steps)
    limit("evaluation takes more than " + std::to_string(limits.max_steps) + " steps (the limit for one statement)");
  // The stack grows down: the distance from the statement's frame is what this evaluation uses.
  const auto here = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
  const std::uintptr_t used = budget_->stack_base > here ? budget_->stack_base - here : 0;
  if (budget_->depth > limits.max_depth || used > stack_allowance())
    limit("evaluation nested too deeply (at most " + std::to_string(limits.max_depth) +
          " levels, counted through the calls of user functions, and what the stack holds)");
}

Value Evaluator::eval_name(const Expr& expr, const Name& name) {
  if (params_ != nullptr)
    if (auto p = params_->find(name.name); p != params_->end()) return p->second;
  if (auto v = session_.variables.find(name.name); v != session_.variables.end()) return v->second;
  if (name.name == "ans") {
    if (!session_.ans) fail(expr.span, "'ans' has no value yet: no expression has been evaluated");
    return *session_.ans;
  }
  if (const Constant* c = find_constant(name.name)) {
    Value v = c->make(session_);
    return session_.settings.approximate ? to_approximate(v) : v;
  }
  if (find_builtin(name.name) != nullptr || session_.functions.count(name.name) != 0)
    fail(expr.span, "'" + name.name + "' is a function; call it as " + name.name + "(…)");
  if (is_command_word(name.name)) fail(expr.span, "unknown name '" + name.name + "'" + k_command_hint);
  // a, θ, v̂: a letter of a formula, more likely meant as a symbol than as a misspelt constant
  if (diag::display_width(name.name) == 1)  // one letter and its marks (v̂, q̌)
    fail(expr.span, "unknown name '" + name.name + "'; give " + name.name + " a value first (" + name.name +
                        " = 2), or declare it: sym " + name.name);
  std::string hint = suggest(session_, name.name, false);
  fail(expr.span, "unknown name '" + name.name + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

Value Evaluator::eval_unary(const Expr& expr, const Unary& unary) {
  Value x = eval(*unary.operand);
  try {
    return apply_unary(expr, unary, x);
  } catch (const number::SymbolicError& e) {
    const char* glyph = unary.op == UnaryOp::cube_root ? "∛" : unary.op == UnaryOp::fourth_root ? "∜" : "√";
    fail(expr.span, std::string(glyph) + " " + e.detail());  // "∛ needs numbers: a is a symbol"
  }
}

Value Evaluator::apply_unary(const Expr& expr, const Unary& unary, const Value& x) {
  switch (unary.op) {
    case UnaryOp::neg: return negate(x);
    case UnaryOp::plus: return x;
    case UnaryOp::sqrt:
      if (kind_of(x) != Kind::scalar) fail(expr.span, "√ takes a scalar, got " + a_kind(x));
      return sqrt(std::get<Number>(x));
    case UnaryOp::cube_root:
    case UnaryOp::fourth_root: {
      // ∛x = x^(1/3), real for any real x; ∜x = x^(1/4) for x ≥ 0 only, as √x.
      const bool cube = unary.op == UnaryOp::cube_root;
      const char* sign = cube ? "∛" : "∜";
      if (kind_of(x) != Kind::scalar) fail(expr.span, std::string(sign) + " takes a scalar, got " + a_kind(x));
      const Number& n = std::get<Number>(x);
      if (!cube && n.sign() < 0) fail(expr.span, "fourth root of a negative number");
      return pow(n, Number::rational(session_.context, 1, cube ? 3 : 4));
    }
    case UnaryOp::degree: {
      // a vector of angles, such as joint angles [17, -23, 41]°, is converted component by component
      if (kind_of(x) != Kind::scalar && kind_of(x) != Kind::vector)
        fail(expr.span, "° takes a scalar angle or a vector of angles, got " + a_kind(x));
      Number deg = Number::pi(session_.context) / Number::integer(session_.context, 180);
      return multiply(Value(session_.settings.approximate ? deg.to_approximate() : deg), x);
    }
  }
  return x;
}

namespace {

Value apply_binary(BinaryOp op, const Value& a, const Value& b) {
  switch (op) {
    case BinaryOp::add: return add(a, b);
    case BinaryOp::sub: return subtract(a, b);
    case BinaryOp::mul: return multiply(a, b);
    case BinaryOp::div: return divide(a, b);
    case BinaryOp::pow: return power(a, b);
    case BinaryOp::cross: return cross_product(a, b);
    case BinaryOp::eq: return Boolean{compare_equal(a, b)};
    case BinaryOp::ne: return Boolean{!compare_equal(a, b)};
    case BinaryOp::same_rotation: return Boolean{same_rotation(a, b)};
  }
  return a;
}

}  // namespace

Value Evaluator::eval_binary(const Expr& expr, const Binary& binary) {
  Value a = eval(*binary.lhs);
  Value b = eval(*binary.rhs);
  try {
    const diag::Events::Place place(session_.context.events, source_, expr.span);
    // one Value in this frame beside a and b: its depth is the depth of the expression
    Value result = apply_binary(binary.op, a, b);
    carry_approximation(result, {&a, &b});
    if (session_.recording_steps > 0)
      record_binary(session_, call_depth_, binary.op, a, b, result,
                    Written{{written(*binary.lhs), written(*binary.rhs)}, written(expr)});
    return result;
  } catch (const number::SymbolicError& e) {
    fail(expr.span, std::string(name(binary.op)) + " " + e.detail());
  } catch (const number::NumberError& e) {
    // a failed division or inverse is the divisor's fault
    fail(binary.op == BinaryOp::div ? binary.rhs->span : expr.span, e.what());
  }
}

// An expression as written, on one line, to name its value in the steps (q, q x, T/2); empty when
// it is longer than a name in a formula should be.
std::string Evaluator::written(const Expr& expr) const {
  std::string_view text = std::string_view(source_->text()).substr(expr.span.begin, expr.span.end - expr.span.begin);
  std::string out;
  for (char c : text) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (!blank) out += c;
    else if (!out.empty() && out.back() != ' ') out += ' ';
  }
  return diag::display_width(out) <= 24 ? out : std::string();
}

// The call as it is written, f(1, 0), on one line; a long one as f(…).
std::string Evaluator::call_text(const Expr& expr, const Call& call) const {
  std::string_view written = std::string_view(source_->text()).substr(expr.span.begin, expr.span.end - expr.span.begin);
  std::string text;
  for (char c : written) {
    bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (!blank) text += c;
    else if (!text.empty() && text.back() != ' ') text += ' ';
  }
  return text.size() <= 40 ? text : call.callee + "(…)";
}

Value Evaluator::eval_call(const Expr& expr, const Call& call) {
  // name = value only where a parameter takes bindings (subs), so that it never passes silently as
  // two arguments
  const Builtin* declared = find_builtin(call.callee);
  for (std::size_t i : call.bound)
    if (session_.functions.count(call.callee) != 0 || declared == nullptr || !declared->parameter(i).bindings)
      fail(diag::Span{call.args[i]->span.begin, call.args[i + 1]->span.end},
           call.callee + " takes no name = value argument here");
  if (auto f = session_.functions.find(call.callee); f != session_.functions.end()) {
    const UserFunction& fn = f->second;
    if (call.args.size() != fn.params.size())
      fail(expr.span, call.callee + " takes " + std::to_string(fn.params.size()) + " argument" +
                          (fn.params.size() == 1 ? "" : "s") + ", got " + std::to_string(call.args.size()));
    if (call_depth_ >= k_max_call_depth)
      fail(expr.span, "calls nested too deeply (limit " + std::to_string(k_max_call_depth) + ")");
    std::map<std::string, Value> frame;
    for (std::size_t i = 0; i < call.args.size(); ++i) frame.emplace(fn.params[i], eval(*call.args[i]));
    // keep the function alive while its body runs, even if the body redefines it
    UserFunction keep = fn;
    Evaluator inner(session_, keep.source);
    inner.params_ = &frame;
    inner.call_depth_ = call_depth_ + 1;
    inner.budget_ = budget_;
    // the worked steps: the call as a heading, its body's steps indented under it, then its value
    std::string heading;
    if (session_.recording_steps > 0) {
      heading = formula_name(call.callee) + "(";
      for (std::size_t i = 0; i < keep.params.size(); ++i) heading += (i ? ", " : "") + formula_name(keep.params[i]);
      heading += ")";
      session_.trace.add(Step{call_depth_, heading, std::nullopt});
    }
    try {
      Value result = inner.eval(*keep.body);
      if (!heading.empty()) session_.trace.add(Step{call_depth_, heading, result});
      return result;
    } catch (EvalError& e) {
      // Ctrl-C and the statement's limits are reported where the user's call is, without the chain
      // of calls they stopped in.
      if (e.whole_statement) throw EvalError{source_, expr.span, e.message, e.interrupted, true};
      // The error stays where it is in the body; it names the innermost call, and each call on
      // the way out adds a note where it is made.
      // A deep recursion keeps its innermost calls and, last, the outermost one.
      if (e.notes.empty()) e.message = "in " + call_text(expr, call) + ": " + e.message;
      EvalNote note{source_, expr.span, "called here"};
      if (e.notes.size() < k_max_notes) e.notes.push_back(std::move(note));
      else e.notes.back() = std::move(note);
      throw;
    }
  }
  const Builtin* b = find_builtin(call.callee);
  if (b == nullptr) {
    if (session_.variables.count(call.callee) != 0 || find_constant(call.callee) != nullptr)
      fail(call.callee_span, "'" + call.callee + "' is not a function; a name before '(' is a call, so write " +
                                 call.callee + "*(…) for a product");
    // the lecture's subscripted names of a function: R_q(x) is R(q, x), F_q̌(x̌) is F(q̌, x̌)
    const std::size_t bar = call.callee.find('_');
    const Builtin* named = bar != std::string::npos && bar > 0 && bar + 1 < call.callee.size()
                               ? find_builtin(call.callee.substr(0, bar))
                               : nullptr;
    if (named != nullptr && named->params.size() >= 2) {
      std::string rest = "…";
      if (call.args.size() == 1) {
        const diag::Span at = call.args[0]->span;
        rest = std::string(std::string_view(source_->text()).substr(at.begin, at.end - at.begin));
      }
      fail(call.callee_span, "unknown function '" + call.callee + "'; the subscript is the first argument: write " +
                                 named->name + "(" + call.callee.substr(bar + 1) + ", " + rest + ")");
    }
    if (is_command_word(call.callee))
      fail(call.callee_span, "unknown function '" + call.callee + "'" + k_command_hint);
    std::string hint = suggest(session_, call.callee, true);
    fail(call.callee_span,
         "unknown function '" + call.callee + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
  }
  int n = static_cast<int>(call.args.size());
  if (n < b->min_args || n > b->max_args) {
    auto count = [](int k) { return std::to_string(k) + (k == 1 ? " argument" : " arguments"); };
    std::string takes = b->max_args == Builtin::k_unbounded ? "at least " + count(b->min_args)
                        : b->min_args == b->max_args      ? count(b->min_args)
                                                          : std::to_string(b->min_args) + " to " + count(b->max_args);
    fail(expr.span, b->name + " takes " + takes + ": " + b->signature + "; got " + std::to_string(n));
  }
  if (b->form != SpecialForm::none) return eval_special(call, *b);
  std::vector<Value> args;
  args.reserve(call.args.size());
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    args.push_back(eval(*call.args[i]));
    // the declaration's kinds, checked where the argument is written
    const Parameter& p = b->parameter(i);
    if ((p.accepts & kinds(kind_of(args.back()))) == 0)
      fail(call.args[i]->span, b->name + ": " + p.name + " must be " + kinds_text(p.accepts) + ", got " +
                                   a_kind(args.back()));
  }
  const diag::Events::Place place(session_.context.events, source_, expr.span);
  Value result;
  try {
    result = b->call(args, session_);
  } catch (const number::SymbolicError& e) {
    fail(expr.span, b->name + " " + e.detail());  // "euler needs numbers: q₀ is a symbol"
  }
  for (const Value& a : args) carry_approximation(result, {&a});
  if (session_.recording_steps > 0) {
    Written names{{}, written(expr)};
    for (const ExprPtr& arg : call.args) names.operands.push_back(written(*arg));
    record_call(session_, call_depth_, *b, args, result, names);
  }
  return result;
}

namespace {

// Records steps for as long as it lives (steps(expr), :steps on).
class Recording {
 public:
  explicit Recording(Session& session, bool on = true) : session_(session), on_(on) {
    if (on_) ++session_.recording_steps;
  }
  ~Recording() {
    if (on_) --session_.recording_steps;
  }
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

 private:
  Session& session_;
  bool on_;
};

}  // namespace

// steps(expr): the argument evaluated while steps are recorded; cost(expr): evaluated in a count
// scope of its own (whose counts also go to the statement's), and the counts are the value.
Value Evaluator::eval_special(const Call& call, const Builtin& b) {
  if (b.form == SpecialForm::steps) {
    const Recording recording(session_);
    return eval_marked(*call.args[0]);
  }
  algebra::CountScope scope;
  eval(*call.args[0]);
  return counts_record(scope.counts(), session_.context);
}

Value Evaluator::evaluate_statement(const Expr& expr) {
  session_.trace = StatementTrace{};
  algebra::CountScope scope;
  const Recording recording(session_, session_.settings.steps);
  Value v = evaluate(expr);
  if (session_.settings.cost) session_.trace.cost = scope.counts();
  return v;
}

// Components by name: x, y, z of a vector; w (the scalar part), x, y, z of a quaternion, as in the
// tuple (w, x, y, z); and the fields of a record, screw(q̌).angle.
Value Evaluator::eval_member(const Expr&, const Member& member) {
  Value object = eval_marked(*member.object);
  // a component of angles in degrees is an angle in degrees
  if (std::holds_alternative<Degrees>(object)) return angle_value(eval_member_of(decay(object), member), true);
  return eval_member_of(std::move(object), member);
}

Value Evaluator::eval_member_of(Value object, const Member& member) {
  const std::string& n = member.name;
  auto axis = [&]() -> int { return n == "x" ? 0 : n == "y" ? 1 : n == "z" ? 2 : -1; };
  switch (kind_of(object)) {
    case Kind::vector:
      if (axis() < 0) fail(member.name_span, "a vector has the components x, y and z, not '" + n + "'");
      return std::get<Vector3>(object)(axis());
    case Kind::quaternion: {
      const Quaternion& q = std::get<Quaternion>(object);
      if (n == "w") return q.scalar();
      if (axis() < 0)
        fail(member.name_span, "a quaternion (w, x, y, z) has the components w, x, y and z, not '" + n + "'");
      return q.vector()(axis());
    }
    case Kind::record: {
      std::string names;
      for (const Field& f : std::get<Record>(object).fields) {
        if (f.name == n) return f.value;
        names += (names.empty() ? "" : ", ") + f.name;
      }
      fail(member.name_span, "this record has the fields " + names + ", not '" + n + "'");
    }
    case Kind::dual_quaternion:
      fail(member.name_span, "a dual quaternion has no component '" + n + "': take real(q̌)." + n + " or dual(q̌)." + n);
    default: break;
  }
  fail(member.name_span, "'." + n + "' takes a vector, a quaternion or a record, got " + a_kind(object));
}

// Four scalars of a tuple from `at` as a quaternion, in the session's order (:order xyzw: the
// scalar last).
Quaternion Evaluator::quaternion_of(const std::vector<Value>& items, std::size_t at) const {
  auto n = [&](std::size_t i) -> const Number& { return std::get<Number>(items[at + i]); };
  if (session_.settings.order == Order::xyzw) return Quaternion::from_components(n(3), n(0), n(1), n(2));
  return Quaternion::from_components(n(0), n(1), n(2), n(3));
}

Value Evaluator::eval_tuple(const Expr& expr, const Tuple& tuple) {
  std::vector<Value> items;
  for (const auto& item : tuple.items) items.push_back(eval(*item));
  auto all = [&](Kind k) {
    return std::all_of(items.begin(), items.end(), [&](const Value& v) { return kind_of(v) == k; });
  };
  auto describe = [&] {
    std::string s = "(";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + std::string(kind_name(kind_of(items[i])));
    return s + ")";
  };
  auto scalar = [&](std::size_t i) { return std::get<Number>(items[i]); };
  // a vector slot of (a, v, aε, vε) also takes the document's 0 for the zero vector
  auto vector_slot = [&](std::size_t i, Vector3& out) {
    if (kind_of(items[i]) == Kind::vector) {
      out = std::get<Vector3>(items[i]);
      return true;
    }
    if (kind_of(items[i]) == Kind::scalar && scalar(i).is_zero()) {
      out = algebra::zero_vector(session_.context);
      return true;
    }
    return false;
  };
  switch (items.size()) {
    case 2:
      if (kind_of(items[0]) == Kind::scalar && kind_of(items[1]) != Kind::quaternion) {
        Vector3 v;
        if (vector_slot(1, v)) return Quaternion(scalar(0), v);  // (a, 0) is (a, (0, 0, 0))
      }
      if ((kind_of(items[0]) == Kind::quaternion || kind_of(items[1]) == Kind::quaternion) &&
          kind_of(items[0]) != Kind::dual_quaternion && kind_of(items[1]) != Kind::dual_quaternion &&
          kind_of(items[0]) != Kind::vector && kind_of(items[1]) != Kind::vector)
        return DualQuaternion(to_quaternion(items[0]), to_quaternion(items[1]));
      break;
    case 3:
      if (all(Kind::scalar)) return algebra::make_vector(scalar(0), scalar(1), scalar(2));
      break;
    case 4: {
      if (all(Kind::scalar)) return quaternion_of(items, 0);
      Vector3 v, v_eps;
      if (kind_of(items[0]) == Kind::scalar && kind_of(items[2]) == Kind::scalar && vector_slot(1, v) &&
          vector_slot(3, v_eps))
        return DualQuaternion::from_parts(scalar(0), v, scalar(2), v_eps);
      break;
    }
    case 8:
      if (all(Kind::scalar))
        return DualQuaternion(quaternion_of(items, 0), quaternion_of(items, 4));
      break;
    default: break;
  }
  fail(expr.span, "a tuple of " + describe() + " has no meaning: " + k_tuple_forms);
}

Value Evaluator::eval_bracket(const Expr& expr, const Bracket& bracket) {
  bool rows = std::all_of(bracket.items.begin(), bracket.items.end(),
                          [](const ExprPtr& item) { return std::holds_alternative<Bracket>(item->node); });
  if (rows) return eval_matrix(expr, bracket);
  std::vector<Value> items;
  for (const auto& item : bracket.items) items.push_back(eval(*item));
  if (items.size() == 3 &&
      std::all_of(items.begin(), items.end(), [](const Value& v) { return kind_of(v) == Kind::scalar; }))
    return algebra::make_vector(std::get<Number>(items[0]), std::get<Number>(items[1]), std::get<Number>(items[2]));
  // [x, y, z, 1]: a homogeneous point, the column a 4×4 matrix multiplies
  if (items.size() == 4 &&
      std::all_of(items.begin(), items.end(), [](const Value& v) { return kind_of(v) == Kind::scalar; })) {
    Matrix column(4, 1);
    for (Eigen::Index i = 0; i < 4; ++i) column(i, 0) = std::get<Number>(items[static_cast<std::size_t>(i)]);
    return column;
  }
  fail(expr.span, "a vector [x, y, z] takes three scalars, got " + std::to_string(items.size()) + " item" +
                      (items.size() == 1 ? "" : "s") +
                      (items.size() == 3 ? " that are not all scalars" : ""));
}

// [[a, b, c], [d, e, f], [g, h, i]]: a bracket of brackets of scalars is a matrix, by rows.
Value Evaluator::eval_matrix(const Expr& expr, const Bracket& bracket) {
  const auto& rows = bracket.items;
  const std::size_t columns = std::get<Bracket>(rows[0]->node).items.size();
  if (rows.size() > 4 || columns > 4)
    fail(expr.span, "a matrix has at most 4 rows and 4 columns, got " + std::to_string(rows.size()) + "×" +
                        std::to_string(columns));
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = std::get<Bracket>(rows[r]->node).items;
    if (row.size() != columns)
      fail(rows[r]->span, "row " + std::to_string(r + 1) + " has " + std::to_string(row.size()) +
                              " entries, row 1 has " + std::to_string(columns));
    for (std::size_t c = 0; c < columns; ++c) {
      Value v = eval(*row[c]);
      if (kind_of(v) != Kind::scalar) fail(row[c]->span, "a matrix entry must be a scalar, got " + a_kind(v));
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = std::get<Number>(std::move(v));
    }
  }
  return m;
}

}  // namespace qc::lang
