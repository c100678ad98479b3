// The algebra of the document over the exact Number: vectors of ℝ³, quaternions in the pair form
// (a, v), and dual quaternions q + ε qε with ε² = 0.
//
// Conventions (stated in the man page as well): Hamilton's product, i j = k; rotations are active,
// R_q(x) = q x q⁻¹ turns the point x, not the frame; a rotation by θ about the unit axis v̂ is
// q = (cos θ/2, sin θ/2 v̂). Failures (the inverse of zero, a zero axis) throw number::NumberError.
#pragma once

#include <array>
#include <utility>

#include "algebra/eigen_number.hpp"

namespace qc::algebra {

using number::Context;
using number::Number;
using Vector3 = Eigen::Matrix<Number, 3, 1>;

Vector3 make_vector(Number x, Number y, Number z);
Vector3 zero_vector(Context& ctx);
Number dot(const Vector3& a, const Vector3& b);
// ‖v‖, as |v_i| when only one component is nonzero: sqrt(x²) is not always simplified back to
// |x| (an exact |x| = π/4 keeps cos ‖v‖ exact), and no square of a large component passes the
// size limit the norm itself is far within (‖(10^20000, 0, 0)‖).
Number norm(const Vector3& v);
Vector3 cross(const Vector3& a, const Vector3& b);
bool is_zero(const Vector3& v);
bool equal(const Vector3& a, const Vector3& b);
bool is_exact(const Vector3& v);

class Quaternion {
 public:
  Quaternion() = default;
  Quaternion(Number a, Vector3 v) : a_(std::move(a)), v_(std::move(v)) {}
  static Quaternion from_components(Number w, Number x, Number y, Number z);
  static Quaternion real(Number a);
  static Quaternion pure(Vector3 v);
  static Quaternion one(Context& ctx);

  const Number& scalar() const { return a_; }
  const Vector3& vector() const { return v_; }
  // w, x, y, z
  std::array<Number, 4> components() const { return {a_, v_(0), v_(1), v_(2)}; }
  Context& context() const { return a_.context(); }

  // (a, v) + (b, u) = (a + b, v + u)
  friend Quaternion operator+(const Quaternion& p, const Quaternion& q);
  friend Quaternion operator-(const Quaternion& p, const Quaternion& q);
  Quaternion operator-() const;
  // (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u)
  friend Quaternion operator*(const Quaternion& p, const Quaternion& q);
  friend Quaternion operator*(const Number& s, const Quaternion& q);
  friend Quaternion operator*(const Quaternion& q, const Number& s) { return s * q; }
  friend Quaternion operator/(const Quaternion& q, const Number& s);

  // q̄ = (a, −v)
  Quaternion conj() const;
  // ‖q‖² = a² + ⟨v, v⟩
  Number norm2() const;
  Number norm() const;
  // q⁻¹ = q̄ / ‖q‖²
  Quaternion inverse() const;
  // q / ‖q‖
  Quaternion normalized() const;
  bool is_zero() const;
  bool is_exact() const;
  friend bool operator==(const Quaternion& p, const Quaternion& q);

 private:
  Number a_;
  Vector3 v_;
};

// R_q(x) = q x q⁻¹, x embedded as the pure quaternion (0, x); any nonzero q (its norm cancels).
Vector3 rotate(const Quaternion& q, const Vector3& x);
Quaternion rotate(const Quaternion& q, const Quaternion& x);
// (cos θ/2, sin θ/2 v̂) with v̂ = axis / ‖axis‖; a zero axis is an error.
Quaternion axis_angle(const Vector3& axis, const Number& theta);

class DualQuaternion {
 public:
  DualQuaternion() = default;
  DualQuaternion(Quaternion real, Quaternion dual) : real_(std::move(real)), dual_(std::move(dual)) {}
  // (a, v, aε, vε)
  static DualQuaternion from_parts(Number a, Vector3 v, Number a_eps, Vector3 v_eps);
  // The point x̌ = (1, 0, 0, x).
  static DualQuaternion point(const Vector3& x);
  // The translation by T, (1, 0, 0, T/2).
  static DualQuaternion translation(const Vector3& t);
  // The rotation (q, 0).
  static DualQuaternion rotation(const Quaternion& q);

  const Quaternion& real() const { return real_; }
  const Quaternion& dual() const { return dual_; }
  Context& context() const { return real_.context(); }
  // w, x, y, z, wε, xε, yε, zε
  std::array<Number, 8> components() const;

  friend DualQuaternion operator+(const DualQuaternion& p, const DualQuaternion& q);
  friend DualQuaternion operator-(const DualQuaternion& p, const DualQuaternion& q);
  DualQuaternion operator-() const;
  // (p + ε pε)(q + ε qε) = p q + ε (p qε + pε q)
  friend DualQuaternion operator*(const DualQuaternion& p, const DualQuaternion& q);
  friend DualQuaternion operator*(const Number& s, const DualQuaternion& q);
  friend DualQuaternion operator/(const DualQuaternion& q, const Number& s);

  // The document's conjugate (a, −v, −aε, vε) = (q̄, −q̄ε): quaternion and dual together.
  DualQuaternion conj_combined() const;
  // (q̄, q̄ε)
  DualQuaternion conj_quaternion() const;
  // (q, −qε)
  DualQuaternion conj_dual() const;
  // (q + ε qε)⁻¹ = q⁻¹ − ε q⁻¹ qε q⁻¹; the real part must be nonzero.
  DualQuaternion inverse() const;
  bool is_exact() const;
  friend bool operator==(const DualQuaternion& p, const DualQuaternion& q);

 private:
  Quaternion real_;
  Quaternion dual_;
};

// F_q̌(x̌) = q̌ x̌ q̌̄ with the document's combined conjugate.
DualQuaternion transform(const DualQuaternion& q, const DualQuaternion& x);

// base^e by repeated squaring (e ≥ 0), `one` the identity and `times` the product: the one
// square-and-multiply of quaternion, dual-quaternion and language powers.
template <typename T, typename Times>
T power_by_squaring(T base, unsigned long e, T one, Times times) {
  T out = std::move(one);
  while (e != 0) {
    if ((e & 1UL) != 0) out = times(out, base);
    e >>= 1;
    if (e != 0) base = times(base, base);
  }
  return out;
}

}  // namespace qc::algebra
