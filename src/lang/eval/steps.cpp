// Worked steps, one function an operation of the lecture: the Hamilton product in pair form (and
// the multiplication table for units), sums, scalar multiples, the conjugates, norm, inverse, unit,
// rot, R, F, the dual-quaternion product, trans, point, matrix(q), slerp, dh, exp and log. A
// built-in without steps of its own shows one record, its signature and value.
#include "lang/eval/steps.hpp"

#include <array>

#include "algebra/op_counts.hpp"
#include "algebra/rotation.hpp"
#include "lang/eval/builtins.hpp"

namespace qc::lang {

namespace {

using algebra::Matrix3;
using number::Context;

class Recorder {
 public:
  Recorder(Session& session, int depth) : session_(session), depth_(depth) {}
  void add(std::string formula, Value value) {
    session_.trace.add(Step{depth_, std::move(formula), std::move(value)});
  }
  Session& session() { return session_; }

 private:
  Session& session_;
  int depth_;
};

Number two(Context& ctx) { return Number::integer(ctx, 2); }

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
  return std::string(c[static_cast<std::size_t>(found)].sign() < 0 ? "−" : "") + names[found];
}

// (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u), each part on its own line; i j = k by the table.
void hamilton_product(Recorder& r, const Quaternion& p, const Quaternion& q, const Quaternion& result) {
  std::string pu = unit_name(p), qu = unit_name(q);
  if (!pu.empty() && !qu.empty() && pu != "1" && qu != "1" && pu != "−1" && qu != "−1") {
    r.add(pu + " " + qu + " " + formula_words("(multiplication table)"), result);
    return;
  }
  const Vector3 &v = p.vector(), &u = q.vector();
  Number d = algebra::dot(v, u);
  Vector3 c = algebra::cross(v, u);
  r.add("(a, v)", p);
  r.add("(b, u)", q);
  r.add("⟨v, u⟩", d);
  r.add("v × u", c);
  r.add("ab − ⟨v, u⟩", p.scalar() * q.scalar() - d);
  r.add("a u + b v + v × u", Vector3(u * p.scalar() + v * q.scalar() + c));
  r.add("(a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u)", result);
}

// (p, pε)(q, qε) = (p q, p qε + pε q)
void dual_product(Recorder& r, const DualQuaternion& p, const DualQuaternion& q, const DualQuaternion& result) {
  r.add("(p, pε)", p);
  r.add("(q, qε)", q);
  r.add("p q", result.real());
  r.add("p qε + pε q", result.dual());
  r.add("(p, pε)(q, qε) = (p q, p qε + pε q)", result);
}

// q⁻¹ = q̄ / ‖q‖²
void inverse_steps(Recorder& r, const Quaternion& q, const Quaternion& result, const std::string& name = "q") {
  r.add(name + "̄ = (a, −v)", q.conj());
  r.add("‖" + name + "‖² = a² + ⟨v, v⟩", q.norm2());
  r.add(name + "⁻¹ = " + name + "̄ / ‖" + name + "‖²", result);
}

bool is_quaternion_like(const Value& v) {
  Kind k = kind_of(v);
  return k == Kind::scalar || k == Kind::vector || k == Kind::quaternion;
}

}  // namespace

void record_binary(Session& session, int depth, BinaryOp op, const Value& a, const Value& b, const Value& result) {
  if (op == BinaryOp::eq || op == BinaryOp::ne || op == BinaryOp::same_rotation) return;
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::scalar && kb == Kind::scalar) return;  // arithmetic of numbers, not of the algebra
  algebra::PauseCounting pause;
  Recorder r(session, depth);
  try {
    switch (op) {
      case BinaryOp::add:
      case BinaryOp::sub: {
        const bool add = op == BinaryOp::add;
        const char* sign = add ? " + " : " − ";
        if (ka == Kind::vector && kb == Kind::vector) {
          r.add("v", a);
          r.add("u", b);
          r.add(std::string("v") + sign + "u = (v₁" + sign + "u₁, v₂" + sign + "u₂, v₃" + sign + "u₃)", result);
        } else if (kind_of(result) == Kind::dual_quaternion) {
          r.add("(p, pε)", a);
          r.add("(q, qε)", b);
          r.add(std::string("(p, pε)") + sign + "(q, qε) = (p" + sign + "q, pε" + sign + "qε)", result);
        } else if (kind_of(result) == Kind::matrix) {
          r.add(std::string("A") + sign + "B", result);
        } else {
          r.add("(a, v)", a);
          r.add("(b, u)", b);
          r.add(std::string("(a, v)") + sign + "(b, u) = (a" + sign + "b, v" + sign + "u)", result);
        }
        return;
      }
      case BinaryOp::mul: {
        if (ka == Kind::scalar || kb == Kind::scalar) {
          const Value& s = ka == Kind::scalar ? a : b;
          const Value& x = ka == Kind::scalar ? b : a;
          r.add("s", s);
          switch (kind_of(x)) {
            case Kind::vector: r.add("s v = (s v₁, s v₂, s v₃)", result); break;
            case Kind::quaternion: r.add("s (a, v) = (s a, s v)", result); break;
            case Kind::dual_quaternion: r.add("s (q, qε) = (s q, s qε)", result); break;
            default: r.add("s M", result); break;
          }
          return;
        }
        if (ka == Kind::matrix && kb == Kind::vector) {
          r.add("(M x)ᵢ = Σⱼ Mᵢⱼ xⱼ", result);
          return;
        }
        if (ka == Kind::matrix) {
          r.add("(A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ", result);
          return;
        }
        if (kind_of(result) == Kind::dual_quaternion) {
          dual_product(r, to_dual_quaternion(a), to_dual_quaternion(b), std::get<DualQuaternion>(result));
          return;
        }
        hamilton_product(r, to_quaternion(a), to_quaternion(b), std::get<Quaternion>(result));
        return;
      }
      case BinaryOp::div: {
        if (kb == Kind::scalar) {
          r.add("s", b);
          r.add(kind_of(a) == Kind::vector ? "v / s = (v₁/s, v₂/s, v₃/s)" : "x / s", result);
          return;
        }
        if (is_quaternion_like(b) && kind_of(result) == Kind::quaternion) {
          Quaternion q = to_quaternion(b);
          Quaternion inv = q.inverse();
          inverse_steps(r, q, inv);
          Quaternion p = to_quaternion(a);
          hamilton_product(r, p, inv, std::get<Quaternion>(result));
          r.add("p / q = p q⁻¹", result);
          return;
        }
        r.add("p / q = p q⁻¹", result);
        return;
      }
      case BinaryOp::pow: {
        // q⁻¹ written as a power is the inverse, with its steps
        const bool minus_one = kb == Kind::scalar && std::get<Number>(b).is_exact() && (-std::get<Number>(b)).is_one();
        if (minus_one && is_quaternion_like(a) && kind_of(result) == Kind::quaternion)
          return inverse_steps(r, to_quaternion(a), std::get<Quaternion>(result));
        if (minus_one && ka == Kind::dual_quaternion) {
          const DualQuaternion& d = std::get<DualQuaternion>(a);
          inverse_steps(r, d.real(), d.real().inverse());
          return r.add("(q, qε)⁻¹ = (q⁻¹, −q⁻¹ qε q⁻¹)", result);
        }
        r.add("n", b);
        r.add("xⁿ", result);
        return;
      }
      case BinaryOp::cross:
        r.add("v", a);
        r.add("u", b);
        r.add("v × u = (v₂u₃ − v₃u₂, v₃u₁ − v₁u₃, v₁u₂ − v₂u₁)", result);
        return;
      default: return;
    }
  } catch (const number::NumberError&) {
    // an intermediate that cannot be shown: the steps so far stand, the result is already known
  } catch (const TypeError&) {
  }
}

namespace {

void rot_steps(Recorder& r, const Vector3& axis, const Number& theta, const Quaternion& result) {
  Number n = sqrt(algebra::dot(axis, axis));
  Vector3 unit = axis / n;
  Number half = theta / two(theta.context());
  r.add("‖v‖ = √⟨v, v⟩", n);
  r.add("v̂ = v / ‖v‖", unit);
  r.add("θ/2", half);
  r.add("cos θ/2", cos(half));
  r.add("sin θ/2", sin(half));
  r.add("q = (cos θ/2, sin θ/2 v̂)", result);
}

void r_steps(Recorder& r, const Quaternion& q, const Value& x, const Value& result) {
  Quaternion xq = to_quaternion(x);
  if (kind_of(x) == Kind::vector) r.add("x̌ = (0, x)", xq);
  Quaternion inv = q.inverse();
  r.add("q⁻¹ = q̄ / ‖q‖²", inv);
  Quaternion qx = q * xq;
  r.add("q x", qx);
  r.add("q x q⁻¹", qx * inv);
  r.add("R_q(x) = q x q⁻¹", result);
}

void f_steps(Recorder& r, const DualQuaternion& q, const Value& x, const Value& result) {
  DualQuaternion xd =
      kind_of(x) == Kind::vector ? DualQuaternion::point(std::get<Vector3>(x)) : std::get<DualQuaternion>(x);
  if (kind_of(x) == Kind::vector) r.add("x̌ = (1, 0, 0, x)", xd);
  DualQuaternion c = q.conj_combined();
  r.add("q̌̄ = (a, −v, −aε, vε) " + formula_words("(the document's conjugate: quaternion and dual together)"), c);
  DualQuaternion qx = q * xd;
  r.add("q̌ x̌", qx);
  r.add("q̌ x̌ q̌̄", qx * c);
  r.add("F_q̌(x̌) = q̌ x̌ q̌̄", result);
}

void matrix_steps(Recorder& r, const Quaternion& q, const Value& result) {
  Number n2 = q.norm2();
  r.add("‖q‖² = a² + b² + c² + d²", n2);
  const Matrix& m = std::get<Matrix>(result);
  r.add("(a² + b² − c² − d², 2(bc − ad), 2(bd + ac)) / ‖q‖²", algebra::make_vector(m(0, 0), m(0, 1), m(0, 2)));
  r.add("(2(bc + ad), a² − b² + c² − d², 2(cd − ab)) / ‖q‖²", algebra::make_vector(m(1, 0), m(1, 1), m(1, 2)));
  r.add("(2(bd − ac), 2(cd + ab), a² − b² − c² + d²) / ‖q‖²", algebra::make_vector(m(2, 0), m(2, 1), m(2, 2)));
  r.add("R = matrix(q)", result);
}

void slerp_steps(Recorder& r, const Quaternion& q0_in, const Quaternion& q1_in, const Number& t, const Value& result) {
  Quaternion q0 = q0_in.normalized(), q1 = q1_in.normalized();
  Number d = q0.scalar() * q1.scalar() + algebra::dot(q0.vector(), q1.vector());
  if (d.sign() < 0) {
    q1 = -q1;
    d = -d;
    r.add("q₁ ↦ −q₁ " + formula_words("(the shorter arc)"), q1);
  }
  r.add("cos Ω = ⟨q₀, q₁⟩", d);
  Quaternion rel = q0.conj() * q1;
  r.add("q₀⁻¹ q₁", rel);
  if (!d.is_one() && q0.is_exact() && q1.is_exact()) {
    Number omega = acos(d);
    r.add("Ω", omega);
    Number s = sin(omega);
    r.add("w₀ = sin((1 − t)Ω) / sin Ω", sin((t.one() - t) * omega) / s);
    r.add("w₁ = sin(t Ω) / sin Ω", sin(t * omega) / s);
  }
  r.add("slerp = q₀ (q₀⁻¹ q₁)ᵗ = w₀ q₀ + w₁ q₁", result);
}

void dh_steps(Recorder& r, std::span<const Value> args, bool modified, const Value& result) {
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
  if (!modified) {
    DualQuaternion a = rot_about(2, num(0)), b = DualQuaternion::translation(algebra::make_vector(zero, zero, num(1))),
                   c = DualQuaternion::translation(algebra::make_vector(num(2), zero, zero)), d = rot_about(0, num(3));
    r.add("Rot_z(θ) = (cos θ/2, (0, 0, sin θ/2), 0, 0)", a);
    r.add("Trans_z(d) = (1, 0, 0, (0, 0, d/2))", b);
    r.add("Trans_x(a) = (1, 0, 0, (a/2, 0, 0))", c);
    r.add("Rot_x(α) = (cos α/2, (sin α/2, 0, 0), 0, 0)", d);
    r.add("Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)", result);
  } else {
    DualQuaternion a = rot_about(0, num(0)), b = DualQuaternion::translation(algebra::make_vector(num(1), zero, zero)),
                   c = rot_about(2, num(2)), d = DualQuaternion::translation(algebra::make_vector(zero, zero, num(3)));
    r.add("Rot_x(α) = (cos α/2, (sin α/2, 0, 0), 0, 0)", a);
    r.add("Trans_x(a) = (1, 0, 0, (a/2, 0, 0))", b);
    r.add("Rot_z(θ) = (cos θ/2, (0, 0, sin θ/2), 0, 0)", c);
    r.add("Trans_z(d) = (1, 0, 0, (0, 0, d/2))", d);
    r.add("Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)", result);
  }
}

}  // namespace

void record_call(Session& session, int depth, const Builtin& b, std::span<const Value> args, const Value& result) {
  if (b.library == "Scalar functions" || b.library == "Teaching") return;
  algebra::PauseCounting pause;
  Recorder r(session, depth);
  const std::string& name = b.name;
  auto kind = [&](std::size_t i) { return kind_of(args[i]); };
  try {
    if (name == "rot")
      return rot_steps(r, std::get<Vector3>(args[0]), std::get<Number>(args[1]), std::get<Quaternion>(result));
    if (name == "R") return r_steps(r, to_quaternion(args[0]), args[1], result);
    if (name == "F") return f_steps(r, to_dual_quaternion(args[0]), args[1], result);
    if (name == "conj") {
      if (kind(0) == Kind::dual_quaternion)
        return r.add(
            "q̌̄ = (a, −v, −aε, vε) " + formula_words("(the document's conjugate: quaternion and dual together)"),
            result);
      if (kind(0) == Kind::quaternion) return r.add("q̄ = (a, −v)", result);
      if (kind(0) == Kind::vector) return r.add("v̄ = −v", result);
      return r.add("ā = a", result);
    }
    if (name == "qconj" && kind(0) == Kind::dual_quaternion)
      return r.add("(q̄, q̄ε) " + formula_words("(the quaternion conjugate of both parts)"), result);
    if (name == "dconj" && kind(0) == Kind::dual_quaternion)
      return r.add("(q, −qε) " + formula_words("(the dual conjugate)"), result);
    if ((name == "norm" || name == "unit") && kind(0) == Kind::quaternion) {
      const Quaternion& q = std::get<Quaternion>(args[0]);
      r.add("‖q‖² = a² + ⟨v, v⟩", q.norm2());
      if (name == "norm") return r.add("‖q‖ = √(a² + ⟨v, v⟩)", result);
      r.add("‖q‖ = √(a² + ⟨v, v⟩)", q.norm());
      return r.add("q / ‖q‖", result);
    }
    if ((name == "norm" || name == "unit") && kind(0) == Kind::vector) {
      if (name == "norm") return r.add("‖v‖ = √⟨v, v⟩", result);
      const Vector3& v = std::get<Vector3>(args[0]);
      r.add("‖v‖ = √⟨v, v⟩", sqrt(algebra::dot(v, v)));
      return r.add("v / ‖v‖", result);
    }
    if (name == "norm2" && kind(0) == Kind::quaternion) return r.add("‖q‖² = a² + ⟨v, v⟩", result);
    if (name == "norm2" && kind(0) == Kind::vector) return r.add("‖v‖² = ⟨v, v⟩", result);
    if (name == "inv") {
      if (kind(0) == Kind::quaternion || kind(0) == Kind::vector)
        return inverse_steps(r, to_quaternion(args[0]), std::get<Quaternion>(result));
      if (kind(0) == Kind::dual_quaternion) {
        const DualQuaternion& d = std::get<DualQuaternion>(args[0]);
        inverse_steps(r, d.real(), d.real().inverse());
        return r.add("(q, qε)⁻¹ = (q⁻¹, −q⁻¹ qε q⁻¹)", result);
      }
      return r.add("1/a", result);
    }
    if (name == "dot") {
      if (kind(0) == Kind::vector && kind(1) == Kind::vector) return r.add("⟨v, u⟩ = v₁u₁ + v₂u₂ + v₃u₃", result);
      return r.add("⟨p, q⟩ = a b + ⟨v, u⟩", result);
    }
    if (name == "cross") return r.add("v × u = (v₂u₃ − v₃u₂, v₃u₁ − v₁u₃, v₁u₂ − v₂u₁)", result);
    if (name == "trans") return r.add("q̌_T = (1, 0, 0, T/2)", result);
    if (name == "point") return r.add("x̌ = (1, 0, 0, x)", result);
    if (name == "matrix" && kind(0) == Kind::quaternion) return matrix_steps(r, std::get<Quaternion>(args[0]), result);
    if (name == "slerp")
      return slerp_steps(r, to_quaternion(args[0]), to_quaternion(args[1]), std::get<Number>(args[2]), result);
    if (name == "dh" || name == "mdh") return dh_steps(r, args, name == "mdh", result);
    if (name == "exp" && kind(0) == Kind::quaternion) {
      const Quaternion& q = std::get<Quaternion>(args[0]);
      r.add("‖v‖", sqrt(algebra::dot(q.vector(), q.vector())));
      return r.add("exp(a, v) = eᵃ (cos ‖v‖, sin ‖v‖ v̂)", result);
    }
    if (name == "log" && kind(0) == Kind::quaternion) {
      const Quaternion& q = std::get<Quaternion>(args[0]);
      Number n = q.norm();
      r.add("‖q‖ = √(a² + ⟨v, v⟩)", n);
      r.add("φ = acos(a / ‖q‖)", acos(q.scalar() / n));
      return r.add("log q = (ln ‖q‖, φ v̂)", result);
    }
    if (name == "euler") {
      algebra::Matrix3 m = algebra::rotation_matrix(to_quaternion(args[0]));
      Matrix entries(3, 3);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) entries(i, j) = m(i, j);
      r.add("R = matrix(q)", entries);
      return r.add("(a, b, c) = atan2 / asin " + formula_words("of the entries of R"), decay(result));
    }
    r.add(b.signature, decay(result));
  } catch (const number::NumberError&) {
  } catch (const TypeError&) {
  }
}

}  // namespace qc::lang
