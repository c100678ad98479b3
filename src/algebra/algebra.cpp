// The document's formulas, one function each; the pair form (a, v) is the working
// representation because the document states every operation in it.
#include "algebra/algebra.hpp"

#include <Eigen/Geometry>

#include "algebra/op_counts.hpp"

namespace qc::algebra {

using number::NumberError;

Vector3 make_vector(Number x, Number y, Number z) {
  Vector3 v;
  v << std::move(x), std::move(y), std::move(z);
  return v;
}

Vector3 zero_vector(Context& ctx) {
  Number z = Number::integer(ctx, 0);
  return make_vector(z, z, z);
}

// ⟨v, u⟩: 3 mul + 2 add
Number dot(const Vector3& a, const Vector3& b) {
  count(3, 2);
  return a(0) * b(0) + a(1) * b(1) + a(2) * b(2);
}

// v × u: 6 mul + 3 add
Vector3 cross(const Vector3& a, const Vector3& b) {
  count(6, 3);
  return a.cross(b);
}

bool is_zero(const Vector3& v) { return v(0).is_zero() && v(1).is_zero() && v(2).is_zero(); }

bool equal(const Vector3& a, const Vector3& b) { return a(0) == b(0) && a(1) == b(1) && a(2) == b(2); }

bool is_exact(const Vector3& v) { return v(0).is_exact() && v(1).is_exact() && v(2).is_exact(); }

// ---- Quaternion ----

Quaternion Quaternion::from_components(Number w, Number x, Number y, Number z) {
  return Quaternion(std::move(w), make_vector(std::move(x), std::move(y), std::move(z)));
}

Quaternion Quaternion::real(Number a) {
  Vector3 v = zero_vector(a.context());
  return Quaternion(std::move(a), std::move(v));
}

Quaternion Quaternion::pure(Vector3 v) {
  Number zero = v(0).zero();
  return Quaternion(std::move(zero), std::move(v));
}

Quaternion Quaternion::one(Context& ctx) { return real(Number::integer(ctx, 1)); }

Quaternion operator+(const Quaternion& p, const Quaternion& q) {
  count(0, 4);
  return Quaternion(p.a_ + q.a_, p.v_ + q.v_);
}

Quaternion operator-(const Quaternion& p, const Quaternion& q) {
  count(0, 4);
  return Quaternion(p.a_ - q.a_, p.v_ - q.v_);
}

Quaternion Quaternion::operator-() const { return Quaternion(-a_, -v_); }

// ab, a u, b v: 7 mul; ab − ⟨v, u⟩ and the two vector sums: 7 add; with ⟨v, u⟩ and v × u, 16 mul + 12 add
Quaternion operator*(const Quaternion& p, const Quaternion& q) {
  count(7, 7);
  Vector3 v = q.v_ * p.a_ + p.v_ * q.a_ + cross(p.v_, q.v_);
  return Quaternion(p.a_ * q.a_ - dot(p.v_, q.v_), std::move(v));
}

Quaternion operator*(const Number& s, const Quaternion& q) {
  count(4, 0);
  return Quaternion(s * q.a_, q.v_ * s);
}

Quaternion operator/(const Quaternion& q, const Number& s) {
  if (s.is_zero()) throw NumberError("division by zero");
  count(0, 0, 4);
  return Quaternion(q.a_ / s, q.v_ / s);
}

Quaternion Quaternion::conj() const { return Quaternion(a_, -v_); }

// a² + ⟨v, v⟩: 4 mul + 3 add
Number Quaternion::norm2() const {
  count(1, 1);
  return a_ * a_ + dot(v_, v_);
}

namespace {
// The one nonzero number of xs, or null when none or several are nonzero.
const Number* sole_nonzero(std::initializer_list<const Number*> xs) {
  const Number* only = nullptr;
  for (const Number* x : xs) {
    if (x->is_zero()) continue;
    if (only != nullptr) return nullptr;
    only = x;
  }
  return only;
}
}  // namespace

Number norm(const Vector3& v) {
  if (is_zero(v)) return v(0).zero();
  if (const Number* x = sole_nonzero({&v(0), &v(1), &v(2)})) return abs(*x);
  Number n2 = dot(v, v);
  count(0, 0, 0, 1);
  return sqrt(n2);
}

// ‖q‖, as |q_i| when only one component is nonzero, as norm(v) is.
Number Quaternion::norm() const {
  if (const Number* x = sole_nonzero({&a_, &v_(0), &v_(1), &v_(2)})) return abs(*x);
  Number n2 = norm2();
  count(0, 0, 0, 1);
  return sqrt(n2);
}

Quaternion Quaternion::inverse() const {
  Number n2 = norm2();
  if (n2.is_zero()) throw NumberError("the zero quaternion has no inverse");
  return conj() / n2;
}

Quaternion Quaternion::normalized() const {
  Number n = norm();
  if (n.is_zero()) throw NumberError("the zero quaternion has no direction to normalise");
  return *this / n;
}

bool Quaternion::is_zero() const { return a_.is_zero() && algebra::is_zero(v_); }

bool Quaternion::is_exact() const { return a_.is_exact() && algebra::is_exact(v_); }

bool operator==(const Quaternion& p, const Quaternion& q) { return p.a_ == q.a_ && equal(p.v_, q.v_); }

Quaternion rotate(const Quaternion& q, const Quaternion& x) { return q * x * q.inverse(); }

Vector3 rotate(const Quaternion& q, const Vector3& x) { return rotate(q, Quaternion::pure(x)).vector(); }

Quaternion axis_angle(const Vector3& axis, const Number& theta) {
  Number n2 = dot(axis, axis);
  count(0, 0, 0, 1);
  Number n = sqrt(n2);
  if (n.is_zero()) throw NumberError("the rotation axis is the zero vector");
  // θ/2, v / ‖v‖, cos and sin of θ/2, sin θ/2 v̂
  count(3, 0, 4, 0, 2);
  Number half = theta / Number::integer(theta.context(), 2);
  Vector3 unit = axis / n;
  return Quaternion(cos(half), unit * sin(half));
}

// ---- DualQuaternion ----

DualQuaternion DualQuaternion::from_parts(Number a, Vector3 v, Number a_eps, Vector3 v_eps) {
  return DualQuaternion(Quaternion(std::move(a), std::move(v)), Quaternion(std::move(a_eps), std::move(v_eps)));
}

DualQuaternion DualQuaternion::point(const Vector3& x) {
  return DualQuaternion(Quaternion::one(x(0).context()), Quaternion::pure(x));
}

DualQuaternion DualQuaternion::translation(const Vector3& t) {
  count(0, 0, 3);  // T/2
  return DualQuaternion(Quaternion::one(t(0).context()), Quaternion::pure(t / Number::integer(t(0).context(), 2)));
}

DualQuaternion DualQuaternion::rotation(const Quaternion& q) {
  return DualQuaternion(q, Quaternion::real(q.scalar().zero()));
}

std::array<Number, 8> DualQuaternion::components() const {
  auto r = real_.components();
  auto d = dual_.components();
  return {r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]};
}

DualQuaternion operator+(const DualQuaternion& p, const DualQuaternion& q) {
  return DualQuaternion(p.real_ + q.real_, p.dual_ + q.dual_);
}

DualQuaternion operator-(const DualQuaternion& p, const DualQuaternion& q) {
  return DualQuaternion(p.real_ - q.real_, p.dual_ - q.dual_);
}

DualQuaternion DualQuaternion::operator-() const { return DualQuaternion(-real_, -dual_); }

DualQuaternion operator*(const DualQuaternion& p, const DualQuaternion& q) {
  return DualQuaternion(p.real_ * q.real_, p.real_ * q.dual_ + p.dual_ * q.real_);
}

DualQuaternion operator*(const Number& s, const DualQuaternion& q) { return DualQuaternion(s * q.real_, s * q.dual_); }

DualQuaternion operator/(const DualQuaternion& q, const Number& s) {
  return DualQuaternion(q.real_ / s, q.dual_ / s);
}

DualQuaternion DualQuaternion::conj_combined() const { return DualQuaternion(real_.conj(), -dual_.conj()); }

DualQuaternion DualQuaternion::conj_quaternion() const { return DualQuaternion(real_.conj(), dual_.conj()); }

DualQuaternion DualQuaternion::conj_dual() const { return DualQuaternion(real_, -dual_); }

DualQuaternion DualQuaternion::inverse() const {
  if (real_.is_zero()) throw NumberError("a dual quaternion with zero real part has no inverse");
  Quaternion r = real_.inverse();
  return DualQuaternion(r, -(r * dual_ * r));
}

bool DualQuaternion::is_exact() const { return real_.is_exact() && dual_.is_exact(); }

bool operator==(const DualQuaternion& p, const DualQuaternion& q) { return p.real_ == q.real_ && p.dual_ == q.dual_; }

DualQuaternion transform(const DualQuaternion& q, const DualQuaternion& x) { return q * x * q.conj_combined(); }

}  // namespace qc::algebra
