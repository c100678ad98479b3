// Worked steps, one function an operation of the lecture: the Hamilton product in pair form (and
// the multiplication table for units), sums, scalar multiples, the conjugates, norm, inverse, unit,
// rot, R, F, the dual-quaternion product, trans, point, matrix(q), slerp, dh, exp, log,
// fromvectors and the product matrices. A built-in without a hook shows one record, its signature
// and value. Built-ins reach their hooks through their rows (builtins.cpp); operators through
// k_operator_steps, keyed by (operator, promoted kind).
#include "lang/eval/steps.hpp"

#include <algorithm>
#include <array>

#include "algebra/op_counts.hpp"
#include "algebra/rotation.hpp"

namespace qc::lang {

namespace {

using algebra::Matrix3;
using number::Context;

Number two(Context& ctx) { return Number::integer(ctx, 2); }

// Whether `text` holds `name` as a whole name (not inside a longer one): "q x" holds x, "qx" not.
bool holds_name(std::string_view text, std::string_view name) {
  auto name_byte = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           (static_cast<unsigned char>(c) >= 0x80);
  };
  for (std::size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
    const bool open = at == 0 || !name_byte(text[at - 1]);
    const std::size_t end = at + name.size();
    const bool close = end == text.size() || !name_byte(text[end]);
    if (open && close) return true;
  }
  return false;
}

// `text` with each whole name of `names` (a single letter of a formula, marks after it kept:
// q̄, q⁻¹, R_q) replaced by the user's expression for it.
std::string instantiate(std::string_view text, std::initializer_list<std::pair<std::string_view, std::string>> names) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [letter, with] : names) {
      if (with.empty() || !text.substr(i).starts_with(letter)) continue;
      const std::size_t end = i + letter.size();
      const auto ascii_letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
      if ((i > 0 && ascii_letter(text[i - 1])) || (end < text.size() && ascii_letter(text[end]))) continue;
      out += with;
      i = end;
      replaced = true;
      break;
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

// The unit a quaternion is when it is ±1, ±i, ±j or ±k exactly: its name ("-j"), else empty.
std::string unit_name(const Quaternion& q) {
  static const char* names[] = {"1", "i", "j", "k"};
  auto c = q.components();
  int found = -1;
  for (int n = 0; n < 4; ++n) {
    const Number& x = c[static_cast<std::size_t>(n)];
    if (x.is_zero()) continue;
    if (found >= 0 || !x.is_exact() || !(x.is_one() || (-x).is_one())) return {};
    found = n;
  }
  if (found < 0) return {};
  return std::string(c[static_cast<std::size_t>(found)].sign() < 0 ? "-" : "") + names[found];
}

// "name = formula" when the user's expression names the value, else the formula alone.
std::string named(const std::string& name, const std::string& formula) {
  return name.empty() || name == formula ? formula : name + " = " + formula;
}

// (a, v)(b, u) = (a b − ⟨v, u⟩, a u + b v + v × u), each part on its own line; i j = k by the table.
void hamilton_product(StepWriter& w, const Quaternion& p, const Quaternion& q, const Quaternion& result) {
  std::string pu = unit_name(p), qu = unit_name(q);
  if (!pu.empty() && !qu.empty() && pu != "1" && qu != "1" && pu != "-1" && qu != "-1") {
    w.add(pu + " " + qu + " " + formula_words("(multiplication table)"), result);
    return;
  }
  const std::vector<std::string> l =
      w.letters({{"a", "v", "b", "u"}, {"a₁", "v₁", "a₂", "v₂"}, {"s₁", "w₁", "s₂", "w₂"}});
  const std::string &a = l[0], &v = l[1], &b = l[2], &u = l[3];
  const Vector3 &pv = p.vector(), &qv = q.vector();
  Number d = algebra::dot(pv, qv);
  Vector3 c = algebra::cross(pv, qv);
  w.add(named(w.operand(0, ""), "(" + a + ", " + v + ")"), p);
  w.add(named(w.operand(1, ""), "(" + b + ", " + u + ")"), q);
  w.add("⟨" + v + ", " + u + "⟩", d);
  w.add(v + " × " + u, c);
  w.add(a + " " + b + " − ⟨" + v + ", " + u + "⟩", p.scalar() * q.scalar() - d);
  w.add(a + " " + u + " + " + b + " " + v + " + " + v + " × " + u, Vector3(qv * p.scalar() + pv * q.scalar() + c));
  const std::string form = "(" + a + ", " + v + ")(" + b + ", " + u + ") = (" + a + " " + b + " − ⟨" + v + ", " + u +
                           "⟩, " + a + " " + u + " + " + b + " " + v + " + " + v + " × " + u + ")";
  w.add(named(w.whole(""), form), result);
}

// q̌ť = (q t, q t_ε + q_ε t), the lecture's slide 7
void dual_product(StepWriter& w, const DualQuaternion& p, const DualQuaternion& q, const DualQuaternion& result) {
  const std::vector<std::string> l = w.letters({{"q", "t"}, {"p", "r"}, {"s", "w"}});
  const std::string &a = l[0], &b = l[1];
  w.add(named(w.operand(0, ""), "(" + a + ", " + a + "_ε)"), p);
  w.add(named(w.operand(1, ""), "(" + b + ", " + b + "_ε)"), q);
  w.add(a + " " + b, result.real());
  w.add(a + " " + b + "_ε + " + a + "_ε " + b, result.dual());
  w.add(named(w.whole(""), "(" + a + ", " + a + "_ε)(" + b + ", " + b + "_ε) = (" + a + " " + b + ", " + a + " " + b +
                               "_ε + " + a + "_ε " + b + ")"),
        result);
}

// q⁻¹ = q̄ / ‖q‖², with q the user's expression
void inverse_steps(StepWriter& w, const Quaternion& q, const Quaternion& result, const std::string& name) {
  w.add(name + "̄", q.conj());
  w.add("‖" + name + "‖²", q.norm2());
  w.add(name + "⁻¹ = " + name + "̄ / ‖" + name + "‖²", result);
}

bool is_quaternion_like(const Value& v) {
  Kind k = kind_of(v);
  return k == Kind::scalar || k == Kind::vector || k == Kind::quaternion;
}

// ---- the operators' steps, keyed by (operator, promoted kind) ----

using OperatorSteps = void (*)(StepWriter& w, BinaryOp op, const Value& a, const Value& b, const Value& result);

const char* sign_of(BinaryOp op) { return op == BinaryOp::add ? " + " : " − "; }

void vector_sum(StepWriter& w, BinaryOp op, const Value& a, const Value& b, const Value& result) {
  const std::vector<std::string> l = w.letters({{"v", "u"}, {"v₁", "v₂"}, {"w₁", "w₂"}});
  const std::string s = sign_of(op);
  w.add(named(w.operand(0, ""), l[0]), a);
  w.add(named(w.operand(1, ""), l[1]), b);
  w.add(named(w.whole(""), l[0] + s + l[1]), result);
}

void pair_sum(StepWriter& w, BinaryOp op, const Value& a, const Value& b, const Value& result) {
  const std::vector<std::string> l =
      w.letters({{"a", "v", "b", "u"}, {"a₁", "v₁", "a₂", "v₂"}, {"s₁", "w₁", "s₂", "w₂"}});
  const std::string s = sign_of(op);
  w.add(named(w.operand(0, ""), "(" + l[0] + ", " + l[1] + ")"), a);
  w.add(named(w.operand(1, ""), "(" + l[2] + ", " + l[3] + ")"), b);
  w.add(named(w.whole(""), "(" + l[0] + ", " + l[1] + ")" + s + "(" + l[2] + ", " + l[3] + ") = (" + l[0] + s + l[2] +
                               ", " + l[1] + s + l[3] + ")"),
        result);
}

void dual_sum(StepWriter& w, BinaryOp op, const Value& a, const Value& b, const Value& result) {
  const std::vector<std::string> l = w.letters({{"q", "t"}, {"p", "r"}, {"s", "w"}});
  const std::string s = sign_of(op);
  w.add(named(w.operand(0, ""), "(" + l[0] + ", " + l[0] + "_ε)"), a);
  w.add(named(w.operand(1, ""), "(" + l[1] + ", " + l[1] + "_ε)"), b);
  w.add(named(w.whole(""), "(" + l[0] + ", " + l[0] + "_ε)" + s + "(" + l[1] + ", " + l[1] + "_ε) = (" + l[0] + s +
                               l[1] + ", " + l[0] + "_ε" + s + l[1] + "_ε)"),
        result);
}

void matrix_sum(StepWriter& w, BinaryOp op, const Value&, const Value&, const Value& result) {
  w.add(named(w.whole(""), std::string("A") + sign_of(op) + "B"), result);
}

// s x: the factors as written, the scalar first
void scalar_multiple(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  const bool first = kind_of(a) == Kind::scalar;
  const std::string factor = w.operand(first ? 0 : 1, "");
  if (!factor.empty() && w.whole("") != "") return w.add(w.whole(""), result);
  w.add("s", first ? a : b);
  switch (kind_of(first ? b : a)) {
    case Kind::vector: return w.add("s v = (s v₁, s v₂, s v₃)", result);
    case Kind::quaternion: return w.add("s (a, v) = (s a, s v)", result);
    case Kind::dual_quaternion: return w.add("s (q, q_ε) = (s q, s q_ε)", result);
    default: return w.add("s M", result);
  }
}

void matrix_product(StepWriter& w, BinaryOp, const Value&, const Value& b, const Value& result) {
  if (kind_of(b) == Kind::vector) return w.add(named(w.whole(""), "(M x)ᵢ = Σⱼ Mᵢⱼ xⱼ"), result);
  if (kind_of(b) == Kind::quaternion) return w.add(named(w.whole(""), "(M q)ᵢ = Σⱼ Mᵢⱼ qⱼ"), result);
  w.add(named(w.whole(""), "(A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ"), result);
}

void quaternion_product(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  hamilton_product(w, to_quaternion(a), to_quaternion(b), std::get<Quaternion>(result));
}

void dual_quaternion_product(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  dual_product(w, to_dual_quaternion(a), to_dual_quaternion(b), std::get<DualQuaternion>(result));
}

// x / s: T/2 as written
void scalar_quotient(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  if (!w.whole("").empty()) return w.add(w.whole(""), result);
  w.add("s", b);
  w.add(kind_of(a) == Kind::vector ? "v / s = (v₁/s, v₂/s, v₃/s)" : "x / s", result);
}

// p / q = p q⁻¹
void quaternion_quotient(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  const std::string p = w.factor(0, "p"), q = w.factor(1, "q");
  if (is_quaternion_like(b) && kind_of(result) == Kind::quaternion) {
    Quaternion qq = to_quaternion(b);
    Quaternion inv = qq.inverse();
    inverse_steps(w, qq, inv, q);
    w.add(p + " " + q + "⁻¹", to_quaternion(a) * inv);
  }
  w.add(named(w.whole(""), p + " / " + q + " = " + p + " " + q + "⁻¹"), result);
}

// q⁻¹ written as a power is the inverse, with its steps
void power_steps(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  const bool minus_one =
      kind_of(b) == Kind::scalar && std::get<Number>(b).is_exact() && (-std::get<Number>(b)).is_one();
  const std::string x = w.factor(0, "x");
  if (minus_one && is_quaternion_like(a) && kind_of(result) == Kind::quaternion)
    return inverse_steps(w, to_quaternion(a), std::get<Quaternion>(result), x);
  if (minus_one && kind_of(a) == Kind::dual_quaternion) {
    const DualQuaternion& d = std::get<DualQuaternion>(a);
    inverse_steps(w, d.real(), d.real().inverse(), "q");
    return w.add(x + "⁻¹ = (q⁻¹, −q⁻¹ q_ε q⁻¹)", result);
  }
  w.add("n", b);
  w.add(named(w.whole(""), "xⁿ"), result);
}

void cross_steps(StepWriter& w, BinaryOp, const Value& a, const Value& b, const Value& result) {
  const std::vector<std::string> l = w.letters({{"v", "u"}, {"v₁", "v₂"}, {"w₁", "w₂"}});
  w.add(named(w.operand(0, ""), l[0]), a);
  w.add(named(w.operand(1, ""), l[1]), b);
  w.add(named(w.whole(""), l[0] + " × " + l[1]), result);
}

void quotient_by_name(StepWriter& w, BinaryOp op, const Value& a, const Value& b, const Value& result) {
  quaternion_quotient(w, op, a, b, result);
}

// The kind an operator's steps are chosen by: the promoted kind of its operands, except that a
// product or quotient with a scalar operand is a scalar multiple (Kind::scalar).
Kind step_kind(BinaryOp op, const Value& a, const Value& b, const Value& result) {
  const Kind ka = kind_of(a), kb = kind_of(b);
  if ((op == BinaryOp::mul && (ka == Kind::scalar || kb == Kind::scalar)) ||
      (op == BinaryOp::div && kb == Kind::scalar))
    return Kind::scalar;
  if (ka == Kind::matrix) return Kind::matrix;
  if (op == BinaryOp::pow || op == BinaryOp::cross) return Kind::vector;  // one row each, any kind
  if ((op == BinaryOp::add || op == BinaryOp::sub) && ka == Kind::vector && kb == Kind::vector) return Kind::vector;
  return kind_of(result) == Kind::dual_quaternion ? Kind::dual_quaternion : Kind::quaternion;
}

struct OperatorRow {
  BinaryOp op;
  Kind kind;
  OperatorSteps steps;
};

constexpr OperatorRow k_operator_steps[] = {
    {BinaryOp::add, Kind::vector, vector_sum},
    {BinaryOp::sub, Kind::vector, vector_sum},
    {BinaryOp::add, Kind::quaternion, pair_sum},
    {BinaryOp::sub, Kind::quaternion, pair_sum},
    {BinaryOp::add, Kind::dual_quaternion, dual_sum},
    {BinaryOp::sub, Kind::dual_quaternion, dual_sum},
    {BinaryOp::add, Kind::matrix, matrix_sum},
    {BinaryOp::sub, Kind::matrix, matrix_sum},
    {BinaryOp::mul, Kind::scalar, scalar_multiple},
    {BinaryOp::mul, Kind::matrix, matrix_product},
    {BinaryOp::mul, Kind::quaternion, quaternion_product},
    {BinaryOp::mul, Kind::dual_quaternion, dual_quaternion_product},
    {BinaryOp::div, Kind::scalar, scalar_quotient},
    {BinaryOp::div, Kind::quaternion, quaternion_quotient},
    {BinaryOp::div, Kind::dual_quaternion, quotient_by_name},
    {BinaryOp::pow, Kind::vector, power_steps},
    {BinaryOp::cross, Kind::vector, cross_steps},
};

}  // namespace

void StepWriter::add(std::string formula, Value value) {
  constexpr std::string_view minus = "−";
  std::string text;
  text.reserve(formula.size());
  for (std::size_t i = 0; i < formula.size();) {
    if (std::string_view(formula).substr(i).starts_with(minus)) {
      text += '-';
      i += minus.size();
    } else {
      text += formula[i++];
    }
  }
  session_.trace.add(Step{depth_, std::move(text), std::move(value)});
}

std::string StepWriter::operand(std::size_t i, const std::string& fallback) const {
  if (i >= written_.operands.size() || written_.operands[i].empty()) return fallback;
  return written_.operands[i];
}

std::string StepWriter::factor(std::size_t i, const std::string& fallback) const {
  const std::string text = operand(i, fallback);
  if (text.find_first_of(" +-*/·×") == std::string::npos) return text;
  // bracketed already, or a call f(…): one factor as it stands
  const std::size_t open = text.find_first_of("([");
  if (open != std::string::npos && (text.back() == ')' || text.back() == ']')) {
    int depth = 0;
    std::size_t closes = std::string::npos;
    for (std::size_t k = open; k < text.size(); ++k) {
      if (text[k] == '(' || text[k] == '[') ++depth;
      if ((text[k] == ')' || text[k] == ']') && --depth == 0) {
        closes = k;
        break;
      }
    }
    const bool head_is_name = std::all_of(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(open), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
             static_cast<unsigned char>(c) >= 0x80;
    });
    if (closes == text.size() - 1 && head_is_name) return text;
  }
  return "(" + text + ")";
}

std::string StepWriter::whole(const std::string& fallback) const {
  return written_.whole.empty() ? fallback : written_.whole;
}

std::string StepWriter::definition(std::size_t part) const {
  if (builtin_ == nullptr) return {};
  std::string_view d = builtin_->definition;
  for (std::size_t i = 0; i < part; ++i) {
    const std::size_t semicolon = d.find("; ");
    if (semicolon == std::string_view::npos) return std::string(d);
    d.remove_prefix(semicolon + 2);
  }
  return std::string(d.substr(0, d.find("; ")));
}

std::vector<std::string> StepWriter::letters(std::initializer_list<std::vector<std::string>> choices) const {
  const auto clashes = [&](const std::string& letter) {
    if (session_.variables.count(letter) != 0 || session_.functions.count(letter) != 0) return true;
    for (const std::string& text : written_.operands)
      if (holds_name(text, letter)) return true;
    return false;
  };
  for (const std::vector<std::string>& set : choices)
    if (std::none_of(set.begin(), set.end(), clashes)) return set;
  return *(choices.end() - 1);
}

void record_binary(Session& session, int depth, BinaryOp op, const Value& a, const Value& b, const Value& result,
                   const Written& written) {
  if (op == BinaryOp::eq || op == BinaryOp::ne || op == BinaryOp::same_rotation) return;
  if (kind_of(a) == Kind::scalar && kind_of(b) == Kind::scalar) return;  // arithmetic of numbers
  algebra::PauseCounting pause;
  StepWriter w(session, depth, written);
  const Kind kind = step_kind(op, a, b, result);
  try {
    for (const OperatorRow& row : k_operator_steps)
      if (row.op == op && row.kind == kind) return row.steps(w, op, a, b, result);
  } catch (const number::NumberError&) {
    // an intermediate that cannot be shown: the steps so far stand, the result is already known
  } catch (const TypeError&) {
  }
}

void record_call(Session& session, int depth, const Builtin& b, std::span<const Value> args, const Value& result,
                 const Written& written) {
  if (b.topic == Library::scalars || b.topic == Library::teaching) return;
  algebra::PauseCounting pause;
  StepWriter w(session, depth, written, &b);
  try {
    if (b.steps != nullptr) return b.steps(w, args, result);
    w.add(b.signature, decay(result));
  } catch (const number::NumberError&) {
  } catch (const TypeError&) {
  }
}

namespace steps {

namespace {

std::string combined_conjugate() {
  return "q̌̄ = (a, −v, −a_ε, v_ε) " + formula_words("(the document's conjugate: quaternion and dual together)");
}

}  // namespace

void conj(StepWriter& w, std::span<const Value> args, const Value& result) {
  switch (kind_of(args[0])) {
    case Kind::dual_quaternion: return w.add(combined_conjugate(), result);
    case Kind::quaternion: return w.add(w.definition(0), result);
    case Kind::vector: return w.add("v̄ = −v", result);
    default: return w.add("ā = a", result);
  }
}

void qconj(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) != Kind::dual_quaternion) return conj(w, args, result);
  w.add("(q̄, q̄_ε) " + formula_words("(the quaternion conjugate of both parts)"), result);
}

void dconj(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) == Kind::dual_quaternion)
    w.add("(q, −q_ε) " + formula_words("(the dual conjugate)"), result);
  else
    w.add("x", result);
}

void norm(StepWriter& w, std::span<const Value> args, const Value& result) {
  const std::string x = w.factor(0, "q");
  if (kind_of(args[0]) == Kind::quaternion) {
    w.add("‖" + x + "‖²", std::get<Quaternion>(args[0]).norm2());
    return w.add("‖" + x + "‖ = √(a² + ⟨v, v⟩)", result);
  }
  if (kind_of(args[0]) == Kind::vector) return w.add("‖" + x + "‖ = √⟨v, v⟩", result);
  w.add(w.whole("norm"), decay(result));
}

void norm2(StepWriter& w, std::span<const Value> args, const Value& result) {
  const std::string x = w.factor(0, "q");
  w.add("‖" + x + "‖² " + (kind_of(args[0]) == Kind::vector ? "= ⟨v, v⟩" : "= a² + ⟨v, v⟩"), result);
}

void unit(StepWriter& w, std::span<const Value> args, const Value& result) {
  const std::string x = w.factor(0, "q");
  if (kind_of(args[0]) == Kind::quaternion) {
    w.add("‖" + x + "‖", std::get<Quaternion>(args[0]).norm());
  } else if (kind_of(args[0]) == Kind::vector) {
    const Vector3& v = std::get<Vector3>(args[0]);
    w.add("‖" + x + "‖", sqrt(algebra::dot(v, v)));
  }
  w.add(x + " / ‖" + x + "‖", result);
}

void inv(StepWriter& w, std::span<const Value> args, const Value& result) {
  const std::string x = w.factor(0, "q");
  if (kind_of(args[0]) == Kind::quaternion || kind_of(args[0]) == Kind::vector)
    return inverse_steps(w, to_quaternion(args[0]), std::get<Quaternion>(result), x);
  if (kind_of(args[0]) == Kind::dual_quaternion) {
    const DualQuaternion& d = std::get<DualQuaternion>(args[0]);
    inverse_steps(w, d.real(), d.real().inverse(), "q");
    return w.add(x + "⁻¹ = (q⁻¹, −q⁻¹ q_ε q⁻¹)", result);
  }
  w.add("1/" + x, result);
}

void dot(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) == Kind::vector && kind_of(args[1]) == Kind::vector)
    return w.add("⟨v, u⟩ = v₁u₁ + v₂u₂ + v₃u₃", result);
  w.add("⟨p, q⟩ = a b + ⟨v, u⟩", result);
}

void cross(StepWriter& w, std::span<const Value>, const Value& result) {
  w.add("v × u = (v₂u₃ − v₃u₂, v₃u₁ − v₁u₃, v₁u₂ − v₂u₁)", result);
}

void rot(StepWriter& w, std::span<const Value> args, const Value& result) {
  const Vector3& axis = std::get<Vector3>(args[0]);
  const Number& theta = std::get<Number>(args[1]);
  Number n = sqrt(algebra::dot(axis, axis));
  Number half = theta / two(theta.context());
  w.add("‖v‖ = √⟨v, v⟩", n);
  w.add("v̂ = v / ‖v‖", Vector3(axis / n));
  w.add("θ/2", half);
  w.add("cos(θ/2)", cos(half));
  w.add("sin(θ/2)", sin(half));
  w.add(instantiate(w.definition(), {{"q", w.whole("")}}), result);
}

// R_q(x) = q x q⁻¹, with q and x the user's expressions
void rotate(StepWriter& w, std::span<const Value> args, const Value& result) {
  const Quaternion q = to_quaternion(args[0]);
  const std::string qn = w.factor(0, "q"), xn = w.factor(1, "x");
  Quaternion xq = to_quaternion(args[1]);
  if (kind_of(args[1]) == Kind::vector) w.add("(0, " + xn + ")", xq);
  Quaternion inv = q.inverse();
  w.add(qn + "⁻¹ = " + qn + "̄ / ‖" + qn + "‖²", inv);
  Quaternion qx = q * xq;
  w.add(qn + " " + xn, qx);
  w.add(qn + " " + xn + " " + qn + "⁻¹", qx * inv);
  w.add(instantiate(w.definition(), {{"q", qn}, {"x", xn}}), result);
}

// F_q̌(x̌) = q̌ x̌ q̌̄, with the point x̌ = (1, 0, 0, x) as the lecture keeps it
void transform(StepWriter& w, std::span<const Value> args, const Value& result) {
  const DualQuaternion q = to_dual_quaternion(args[0]);
  const bool vector = kind_of(args[1]) == Kind::vector;
  const DualQuaternion xd =
      vector ? DualQuaternion::point(std::get<Vector3>(args[1])) : std::get<DualQuaternion>(args[1]);
  const std::string qn = w.factor(0, "q̌"), xn = w.factor(1, "x");
  const std::string point = vector ? "(1, 0, 0, " + xn + ")" : xn;
  if (vector) w.add(point, xd);
  DualQuaternion c = q.conj_combined();
  w.add(qn + "̄", c);
  DualQuaternion qx = q * xd;
  w.add(qn + " " + point, qx);
  w.add(qn + " " + point + " " + qn + "̄", qx * c);
  w.add("F(" + w.operand(0, "q̌") + ", " + w.operand(1, "x") + ") = " + qn + " " + point + " " + qn + "̄", result);
}

void trans(StepWriter& w, std::span<const Value>, const Value& result) { w.add(w.definition(), result); }
void point(StepWriter& w, std::span<const Value>, const Value& result) { w.add(w.definition(), result); }

void matrix(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) != Kind::quaternion) return w.add("matrix(q̌) = [R t; 0 1]", result);
  const Quaternion& q = std::get<Quaternion>(args[0]);
  w.add("‖q‖² = a² + b² + c² + d²", q.norm2());
  const Matrix& m = std::get<Matrix>(result);
  w.add("(a² + b² − c² − d², 2(b c − a d), 2(b d + a c)) / ‖q‖²", algebra::make_vector(m(0, 0), m(0, 1), m(0, 2)));
  w.add("(2(b c + a d), a² − b² + c² − d², 2(c d − a b)) / ‖q‖²", algebra::make_vector(m(1, 0), m(1, 1), m(1, 2)));
  w.add("(2(b d − a c), 2(c d + a b), a² − b² − c² + d²) / ‖q‖²", algebra::make_vector(m(2, 0), m(2, 1), m(2, 2)));
  w.add("R = matrix(q)", result);
}

void slerp(StepWriter& w, std::span<const Value> args, const Value& result) {
  Quaternion q0 = to_quaternion(args[0]).normalized(), q1 = to_quaternion(args[1]).normalized();
  const Number& t = std::get<Number>(args[2]);
  Number d = q0.scalar() * q1.scalar() + algebra::dot(q0.vector(), q1.vector());
  if (d.sign() < 0) {
    q1 = -q1;
    d = -d;
    w.add("q₁ ↦ −q₁ " + formula_words("(the shorter arc)"), q1);
  }
  w.add("cos Ω = ⟨q₀, q₁⟩", d);
  w.add("q₀⁻¹ q₁", q0.conj() * q1);
  if (!d.is_one() && q0.is_exact() && q1.is_exact()) {
    Number omega = acos(d);
    w.add("Ω", omega);
    Number s = sin(omega);
    w.add("w₀ = sin((1 − t)Ω) / sin Ω", sin((t.one() - t) * omega) / s);
    w.add("w₁ = sin(t Ω) / sin Ω", sin(t * omega) / s);
  }
  w.add("slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁", result);
}

namespace {

void link_steps(StepWriter& w, std::span<const Value> args, bool modified, const Value& result) {
  Context& ctx = std::get<Number>(args[0]).context();
  Number zero = Number::integer(ctx, 0);
  auto basis = [&](int axis) {
    Vector3 v = algebra::zero_vector(ctx);
    v(axis) = Number::integer(ctx, 1);
    return v;
  };
  auto num = [&](std::size_t i) { return std::get<Number>(args[i]); };
  auto rot_about = [&](int axis, const Number& angle) {
    return DualQuaternion::rotation(algebra::axis_angle(basis(axis), angle));
  };
  const char* rot_z = "Rot_z(θ) = (cos(θ/2), (0, 0, sin(θ/2)), 0, 0)";
  const char* rot_x = "Rot_x(α) = (cos(α/2), (sin(α/2), 0, 0), 0, 0)";
  const char* trans_z = "Trans_z(d) = (1, 0, 0, (0, 0, d/2))";
  const char* trans_x = "Trans_x(a) = (1, 0, 0, (a/2, 0, 0))";
  if (!modified) {
    w.add(rot_z, rot_about(2, num(0)));
    w.add(trans_z, DualQuaternion::translation(algebra::make_vector(zero, zero, num(1))));
    w.add(trans_x, DualQuaternion::translation(algebra::make_vector(num(2), zero, zero)));
    w.add(rot_x, rot_about(0, num(3)));
  } else {
    w.add(rot_x, rot_about(0, num(0)));
    w.add(trans_x, DualQuaternion::translation(algebra::make_vector(num(1), zero, zero)));
    w.add(rot_z, rot_about(2, num(2)));
    w.add(trans_z, DualQuaternion::translation(algebra::make_vector(zero, zero, num(3))));
  }
  w.add(w.definition(), result);
}

}  // namespace

void dh(StepWriter& w, std::span<const Value> args, const Value& result) { link_steps(w, args, false, result); }
void mdh(StepWriter& w, std::span<const Value> args, const Value& result) { link_steps(w, args, true, result); }

void exp(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) != Kind::quaternion) return w.add(w.whole("exp"), decay(result));
  const Quaternion& q = std::get<Quaternion>(args[0]);
  w.add("‖v‖", sqrt(algebra::dot(q.vector(), q.vector())));
  w.add(w.definition(), result);
}

void log(StepWriter& w, std::span<const Value> args, const Value& result) {
  if (kind_of(args[0]) != Kind::quaternion) return w.add(w.whole("log"), decay(result));
  const Quaternion& q = std::get<Quaternion>(args[0]);
  Number n = q.norm();
  w.add("‖q‖ = √(a² + ⟨v, v⟩)", n);
  w.add("φ = acos(a / ‖q‖)", acos(q.scalar() / n));
  w.add("log q = (ln ‖q‖, φ v̂)", result);
}

void euler(StepWriter& w, std::span<const Value> args, const Value& result) {
  Matrix3 m = algebra::rotation_matrix(to_quaternion(args[0]));
  Matrix entries(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) entries(i, j) = m(i, j);
  w.add("R = matrix(q)", entries);
  w.add("(a, b, c) = atan2 / asin " + formula_words("of the entries of R"), decay(result));
}

// q = unit((‖u‖ ‖v‖ + ⟨u, v⟩, u × v)); against u, the half turn about the documented axis
void fromvectors(StepWriter& w, std::span<const Value> args, const Value& result) {
  const Vector3 &u = std::get<Vector3>(args[0]), &v = std::get<Vector3>(args[1]);
  const std::string un = w.factor(0, "u"), vn = w.factor(1, "v");
  Number nu = sqrt(algebra::dot(u, u)), nv = sqrt(algebra::dot(v, v));
  Number d = algebra::dot(u, v);
  Vector3 c = algebra::cross(u, v);
  w.add("‖" + un + "‖ ‖" + vn + "‖", nu * nv);
  w.add("⟨" + un + ", " + vn + "⟩", d);
  w.add(un + " × " + vn, c);
  if (algebra::is_zero(c) && (nu * nv + d).sign() <= 0) {
    w.add("w = unit(" + un + " × e) " + formula_words("(v against u: a half turn about w, at right angles to u)"),
          algebra::half_turn_axis(u));
    return w.add("(0, w)", result);
  }
  w.add("(‖" + un + "‖ ‖" + vn + "‖ + ⟨" + un + ", " + vn + "⟩, " + un + " × " + vn + ")", Quaternion(nu * nv + d, c));
  w.add(instantiate(w.definition(), {{"u", un}, {"v", vn}}), result);
}

void lmatrix(StepWriter& w, std::span<const Value>, const Value& result) { w.add(w.definition(), result); }
void rmatrix(StepWriter& w, std::span<const Value>, const Value& result) { w.add(w.definition(), result); }

}  // namespace steps

}  // namespace qc::lang
