// The `sym` statement's values, :assume, and the "Symbols" library of built-ins.
#include "lang/eval/symbols.hpp"

#include <algorithm>

#include "lang/eval/builtins.hpp"

namespace qc::lang {

using number::NumberError;

Value symbol_value(Session& session, const std::string& name, const std::string& kind) {
  number::Context& ctx = session.context;
  // declared one after another, in this order (the order of the printed terms)
  auto s = [&](const std::string& base, int first) {
    std::vector<Number> out;
    for (int i = first; i < 4; ++i) out.push_back(Number::symbol(ctx, base, std::to_string(i)));
    return out;
  };
  auto quaternion = [&](const std::string& base) {
    auto c = s(base, 0);
    return Quaternion::from_components(c[0], c[1], c[2], c[3]);
  };
  if (kind.empty() || kind == "scalar") return Number::symbol(ctx, name);
  if (kind == "vector") {
    auto c = s(name, 1);
    return algebra::make_vector(c[0], c[1], c[2]);
  }
  if (kind == "quaternion") return quaternion(name);
  if (kind == "dual") {
    Quaternion real = quaternion(name);
    return DualQuaternion(std::move(real), quaternion(name + "ε"));
  }
  throw TypeError("unknown kind '" + kind + "' for sym: the kinds are scalar, vector, quaternion and dual");
}

void declare_symbol(Session& session, const std::string& name, const std::string& kind) {
  Value v = symbol_value(session, name, kind);
  forget_symbol(session, name);
  session.functions.erase(name);
  session.variables.insert_or_assign(name, std::move(v));
  session.symbols.emplace_back(name, kind == "scalar" ? std::string() : kind);
}

void forget_symbol(Session& session, const std::string& name) {
  auto& list = session.symbols;
  list.erase(std::remove_if(list.begin(), list.end(), [&](const auto& s) { return s.first == name; }), list.end());
}

namespace {

// The numbers of a value, component by component.
std::vector<Number> components(const Value& x) {
  switch (kind_of(x)) {
    case Kind::scalar: return {std::get<Number>(x)};
    case Kind::vector: {
      const Vector3& v = std::get<Vector3>(x);
      return {v(0), v(1), v(2)};
    }
    case Kind::quaternion: {
      auto c = std::get<Quaternion>(x).components();
      return {c.begin(), c.end()};
    }
    case Kind::dual_quaternion: {
      auto c = std::get<DualQuaternion>(x).components();
      return {c.begin(), c.end()};
    }
    case Kind::matrix: {
      const Matrix& m = std::get<Matrix>(x);
      std::vector<Number> out;
      for (Eigen::Index i = 0; i < m.size(); ++i) out.push_back(m(i));
      return out;
    }
    default: break;
  }
  throw TypeError(a_kind(x) + " has no numbers");
}

// x with f applied to each of its numbers.
template <typename F>
Value map_numbers(const Value& x, F f) {
  switch (kind_of(x)) {
    case Kind::scalar: return f(std::get<Number>(x));
    case Kind::vector: {
      const Vector3& v = std::get<Vector3>(x);
      return algebra::make_vector(f(v(0)), f(v(1)), f(v(2)));
    }
    case Kind::quaternion: {
      auto c = std::get<Quaternion>(x).components();
      return Quaternion::from_components(f(c[0]), f(c[1]), f(c[2]), f(c[3]));
    }
    case Kind::dual_quaternion: {
      auto c = std::get<DualQuaternion>(x).components();
      return DualQuaternion(Quaternion::from_components(f(c[0]), f(c[1]), f(c[2]), f(c[3])),
                            Quaternion::from_components(f(c[4]), f(c[5]), f(c[6]), f(c[7])));
    }
    case Kind::matrix: {
      Matrix m = std::get<Matrix>(x);
      for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = f(m(i));
      return m;
    }
    default: break;
  }
  throw TypeError(a_kind(x) + " has no numbers");
}

// A binding's symbol side: a symbol value, or the name of one as a string.
Value symbol_side(const Value& x, Session& s) {
  if (kind_of(x) != Kind::text) return x;
  const std::string& name = std::get<Text>(x).text;
  auto it = s.variables.find(name);
  if (it == s.variables.end()) throw NumberError("subs: no symbol '" + name + "' is declared");
  return it->second;
}

Value subs_fn(std::span<const Value> args, Session& s) {
  if (args.size() % 2 == 0) throw NumberError("subs takes pairs after the expression: a symbol and its value");
  std::vector<std::pair<Number, Number>> bindings;
  for (std::size_t i = 1; i + 1 < args.size(); i += 2) {
    Value symbol = symbol_side(args[i], s);
    const Value& value = args[i + 1];
    if (kind_of(value) == Kind::text)
      throw TypeError("subs: the value for a symbol must be a number, vector or quaternion");
    if (kind_of(symbol) != kind_of(value) &&
        !(kind_of(symbol) == Kind::dual_quaternion || kind_of(symbol) == Kind::quaternion))
      throw TypeError("subs: " + a_kind(symbol) + " of symbols takes " + a_kind(symbol) + ", got " + a_kind(value));
    std::vector<Number> names = components(symbol);
    std::vector<Number> values = kind_of(symbol) == Kind::dual_quaternion ? components(to_dual_quaternion(value))
                                 : kind_of(symbol) == Kind::quaternion    ? components(to_quaternion(value))
                                                                          : components(value);
    bool any = false;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k].is_symbolic()) {
        bindings.emplace_back(names[k], values[k]);
        any = true;
      }
    if (!any) throw NumberError("subs: a binding names a symbol, such as a in subs(e, a, 1/2)");
  }
  return map_numbers(args[0], [&](const Number& n) { return number::substitute(n, bindings); });
}

Value expand_fn(std::span<const Value> args, Session&) {
  return map_numbers(args[0], [](const Number& n) { return number::expanded(n); });
}

Value factor_fn(std::span<const Value> args, Session&) {
  return map_numbers(args[0], [](const Number& n) { return number::factored(n); });
}

Value coeff_fn(std::span<const Value> args, Session&) {
  long power = 1;
  if (args.size() > 2 && !std::get<Number>(args[2]).to_long(power))
    throw NumberError("coeff: the power must be a whole number");
  const Number& symbol = std::get<Number>(args[1]);
  return map_numbers(args[0], [&](const Number& n) { return number::coefficient(n, symbol, power); });
}

Value assume_fn(std::span<const Value> args, Session& s) {
  assume_unit(s, args[0]);
  return args[0];
}

const BuiltinRow k_symbols[] = {
    {"subs(expr: algebraic|matrix, bindings=...: algebraic|string)",
     "expr with symbols replaced by values (a = value, or a symbol or its name and its value), evaluated exactly",
     "subs(f(a), a = x) = f(x)", "sym a; subs(a^2 + 1, a = 1/2)", "5/4", subs_fn},
    {"expand(x: algebraic|matrix)", "x multiplied out: no common factor before parentheses",
     "2(a + b) = 2a + 2b", "sym a b; expand(2*(a + b))", "2a + 2b", expand_fn},
    {"factor(x: algebraic|matrix)", "x as a product of irreducible factors over the rationals",
     "a² − b² = (a + b)(a − b)", "sym a b; factor(a^2 - b^2)", "(a + b)(a - b)", factor_fn},
    {"coeff(x: algebraic|matrix, s: scalar, n?: scalar)", "the coefficient of sⁿ (n = 1 if left out) in x",
     "coeff(Σ cₖ sᵏ, s, n) = cₙ", "sym a b; coeff((a + b)^2, a)", "2b", coeff_fn},
    {"assume(x: vector|quaternion|dual)", "x of symbols is a unit: ‖x‖² = 1 from now on (returns x)",
     "q₀² + q₁² + q₂² + q₃² = 1", "sym q : quaternion; assume(q); norm2(q)", "1", assume_fn},
};

}  // namespace

void assume_unit(Session& session, const Value& x) {
  Value real = kind_of(x) == Kind::dual_quaternion ? Value(std::get<DualQuaternion>(x).real()) : x;
  if (kind_of(real) != Kind::vector && kind_of(real) != Kind::quaternion)
    throw TypeError("assume: a unit is a vector, quaternion or dual quaternion of symbols, got " + a_kind(x));
  std::vector<Number> parts = components(real);
  std::string text;
  for (const Number& n : parts) {
    auto names = number::symbol_names(n);
    if (names.size() != 1) {
      text.clear();
      break;
    }
    text += (text.empty() ? "" : " + ") + names[0] + "²";
  }
  if (text.empty() || !number::assume_unit(session.context, parts))
    throw NumberError("assume: the components must be distinct symbols with no assumption yet (sym q : quaternion)");
  session.assumptions.push_back(text + " = 1");
}

std::span<const BuiltinRow> symbol_builtins() { return k_symbols; }

}  // namespace qc::lang
