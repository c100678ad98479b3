// The rotation toolkit over the exact Number: rotation and homogeneous matrices, axis–angle and
// rotation vectors, Euler angles in all twelve sequences, the quaternion exponential, logarithm
// and power, slerp / nlerp / squad, and for dual quaternions the screw parameters, the power,
// sclerp and the Denavit–Hartenberg link.
//
// Exactness. Everything is exact for exact input except where a result has no closed form in
// Calcium: an angle comes out exact when asin/acos/atan recognise it as a rational multiple of π
// (as they do for every rotation built from kπ/q), otherwise it is the approximate value, and so is
// everything computed from it (a power, a slerp). Number has no exp or log: e^a and ln‖q‖ are
// computed in doubles, except that e^0 = 1 and ln 1 = 0 stay exact. An approximate input makes the
// result approximate.
//
// Conventions are those of algebra.hpp (Hamilton's product, active rotations R_q(x) = q x q⁻¹,
// q = (cos θ/2, sin θ/2 v̂)); a dual quaternion q + ε qε moves x to R x + t with t = 2 qε q̄.
// Failures throw number::NumberError with a lower-case user-facing message.
#pragma once

#include <string>
#include <string_view>

#include "algebra/algebra.hpp"

namespace qc::algebra {

using Matrix3 = Eigen::Matrix<Number, 3, 3>;
using Matrix4 = Eigen::Matrix<Number, 4, 4>;

// Approximate input counts as orthogonal / of determinant 1 / a homogeneous last row when every
// entry of MᵀM − I, det M − 1, and the last row minus (0, 0, 0, 1) is at most this in absolute
// value. Exact input is checked exactly. The same bound decides gimbal lock for approximate input
// (|cos β| resp. |sin β| at most this) and the switch from slerp to nlerp (relative angle below it).
inline constexpr double k_rotation_tolerance = 1e-9;
// A matrix within this of a rotation (every entry of MᵀM − I and det M − 1) is taken as one that
// was printed with a few digits (MATLAB and ROS print 6 decimals, orthogonal to about 1e-6):
// from_rotation_matrix then gives Shepperd's quaternion of it made unit, approximately (within
// the same distance of the nearest rotation). Farther, it is an error.
inline constexpr double k_matrix_tolerance = 1e-5;
// A distance such as those two, in messages: "7e-07", "4.4e-05".
std::string short_decimal(double x);

// ---- matrices ----

// The matrix products of the formulas, counted (op_counts.hpp) and computed by Eigen's products.
Matrix3 multiply(const Matrix3& a, const Matrix3& b);
Vector3 multiply(const Matrix3& a, const Vector3& x);
Matrix4 multiply(const Matrix4& a, const Matrix4& b);
// The point x moved by the homogeneous matrix m: the first three entries of m [x; 1].
Vector3 apply(const Matrix4& m, const Vector3& x);

// The rotation matrix of q / ‖q‖: the usual formula in a² + b² − c² − d², 2(bc − ad), … divided
// by ‖q‖², so a non-unit q stays exact. R x = rotate(q, x). The zero quaternion is an error.
Matrix3 rotation_matrix(const Quaternion& q);
// [R t; 0 0 0 1] of a dual quaternion with nonzero real part: R = rotation_matrix(q) and
// t = vec(2 qε q̄) / ‖q‖², the translation of q̌ / ‖q̌‖ (for a unit q̌, t = 2 qε q̄).
Matrix4 homogeneous_matrix(const DualQuaternion& d);
// The unit quaternion of a rotation matrix by Shepperd's method (divide by the largest of 1 + trace,
// 1 + 2M00 − trace, …), accurate near 180°. The scalar part is made nonnegative; at exactly 180°
// (scalar part 0) the first nonzero vector component is made positive. A matrix that is not
// orthogonal, or has determinant −1, is an error ("not a rotation matrix: …"). A matrix off by
// more than k_rotation_tolerance but at most k_matrix_tolerance gives the unit quaternion of
// Shepperd's method, approximately, and a warning (on the context's events) of how far off it was.
Quaternion from_rotation_matrix(const Matrix3& m);
// The unit dual quaternion (q, ½ t q) of [R t; 0 0 0 1]; R must pass from_rotation_matrix and the
// last row must be (0, 0, 0, 1).
DualQuaternion from_homogeneous_matrix(const Matrix4& m);

// ---- axis, angle, rotation vector ----

// The rotation angle of q ≠ 0 in [0, π]: 2 atan2(‖v‖, |a|). The sign of a is folded into axis(), so
// that rotate(axis_angle(axis(q), angle(q)), x) = rotate(q, x). The identity (v = 0) has angle 0 and,
// by convention, axis (1, 0, 0).
Number angle(const Quaternion& q);
Vector3 axis(const Quaternion& q);
// angle(q) · axis(q); the zero vector for the identity.
Vector3 rotvec(const Quaternion& q);
// axis_angle(v, ‖v‖); the zero vector gives the identity 1.
Quaternion from_rotvec(const Vector3& v);

// The shortest rotation taking the direction of u to the direction of v (neither the zero vector):
// q = unit((‖u‖‖v‖ + ⟨u, v⟩, u × v)), which turns by the angle between them about u × v. When v
// points against u the rotation is by π about an axis perpendicular to u, chosen as
// unit(u × e) with e the basis vector of u's smallest component in magnitude (the first of
// equals): fromvectors([1, 0, 0], [-1, 0, 0]) turns about (0, 0, 1).
Quaternion from_vectors(const Vector3& u, const Vector3& v);
// The axis fromvectors uses when v points against u (above).
Vector3 half_turn_axis(const Vector3& u);

// The left and right product matrices of a quaternion as the column (a, b, c, d): for all p, q,
// p q = left_matrix(p) q = right_matrix(q) p.
Matrix4 left_matrix(const Quaternion& p);
Matrix4 right_matrix(const Quaternion& q);

// ---- Euler angles ----

// A sequence is three letters of x, y, z with no letter twice in a row: upper case is intrinsic
// (about the moving axes, R = R_1(a) R_2(b) R_3(c)), lower case extrinsic (about the fixed axes in
// order, R = R_3(c) R_2(b) R_1(a)), as in SciPy: "XYZ" with (a, b, c) is "zyx" with (c, b, a).
// Anything else is an error.
struct EulerAngles {
  Number first, second, third;
  // The second angle is ±π/2 (Tait–Bryan) or 0, π (proper Euler): only first ± third is
  // determined, so third is set to 0 and first carries the whole rotation; euler() warns of it on
  // the context's events.
  bool gimbal_lock = false;
};
// The angles of q ≠ 0 from its rotation matrix by atan2 / asin / acos. For exact q the angles are
// first found in doubles; when each is pπ/q' (q' ≤ 360, to 1e-12) and from_euler of those exact
// values is ±q/‖q‖ exactly, they are returned exact; otherwise atan2/asin/acos of the exact
// entries decide (exact if Calcium recognises a multiple of π, else approximate). First and third
// in (−π, π],
// second in [−π/2, π/2] for Tait–Bryan sequences (three distinct axes) and in [0, π] for proper
// Euler sequences (first axis = third axis).
EulerAngles euler(const Quaternion& q, std::string_view sequence);
// The product of the three axis_angle quaternions in the sequence's order (exact).
Quaternion from_euler(std::string_view sequence, const Number& a, const Number& b, const Number& c);

// ---- exponential, logarithm, power ----

// exp((a, v)) = e^a (cos ‖v‖, sin ‖v‖ v / ‖v‖); e^a is approximate unless a = 0.
Quaternion exp(const Quaternion& q);
// log(q) = (ln ‖q‖, φ v / ‖v‖) with φ = atan2(‖v‖, a) = acos(a / ‖q‖) in [0, π]; ln ‖q‖ is
// approximate unless ‖q‖ = 1. A negative real q (v = 0, a < 0) takes the axis (1, 0, 0), so
// log(−1) = (0, π, 0, 0). The zero quaternion is an error.
Quaternion log(const Quaternion& q);
// q^t = ‖q‖^t (cos tφ, sin tφ v / ‖v‖) with φ and the axis as in log(). An exact integer t with
// |t| ≤ 64 is computed by repeated products instead (exact for any exact q; q^−n = (q⁻¹)^n).
// Exact when ‖q‖^t and tφ are: e.g. pow(axis_angle(z, π/2), 1/2) = axis_angle(z, π/4).
Quaternion pow(const Quaternion& q, const Number& t);
// q^p = exp(log(q) p) for a quaternion exponent p, the logarithm on the left (Quaternion.js's
// order; p log(q) differs when p and q do not commute). A real p is pow(q, t) above, exact where
// that is; 1^p = 1; 0^p = 0 when p's scalar part is positive and an error otherwise; the log of a
// negative real base takes the axis i, as log() does: (−2)^p = exp((ln 2, π i) p).
Quaternion pow(const Quaternion& q, const Quaternion& p);

// ---- interpolation (inputs are normalised first; the zero quaternion is an error) ----

// Spherical linear interpolation q0 (q0⁻¹ q1)^t on the shortest path: q1 is negated when
// ⟨q0, q1⟩ < 0 (it is the same rotation), so the path turns by at most π. For approximate input
// whose relative angle is below k_rotation_tolerance it falls back to nlerp.
Quaternion slerp(const Quaternion& q0, const Quaternion& q1, const Number& t);
// ((1 − t) q0 + t q1) / ‖…‖, with q1 negated when ⟨q0, q1⟩ < 0 as in slerp.
Quaternion nlerp(const Quaternion& q0, const Quaternion& q1, const Number& t);
// Shoemake's spherical quadrangle: slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)).
Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1,
                 const Number& t);

// ---- dual quaternions: screws ----

// The screw of a dual quaternion with nonzero real part (normalised first): the motion is the
// rotation by angle ∈ [0, π] about the line with unit direction axis and Plücker moment
// moment = p × axis (p any point of the line), followed by the translation displacement · axis.
// Then q̌ = (cos θ/2, sin θ/2 l̂) + ε (−d/2 sin θ/2, d/2 cos θ/2 l̂ + sin θ/2 m). A pure translation
// t ≠ 0 has angle 0, axis t / ‖t‖, displacement ‖t‖ and moment 0; the identity has axis (1, 0, 0)
// and everything else 0.
struct Screw {
  Vector3 axis;
  Number angle;
  Number displacement;
  Vector3 moment;
};
Screw screw(const DualQuaternion& d);
// The dual quaternion of a screw (the formula above); moment must be orthogonal to axis.
DualQuaternion from_screw(const Screw& s);

// The logarithm of a unit dual quaternion (of q̌/‖q‖ otherwise): with the dual angle θ + ε d and
// the dual line l̂ + ε m of its screw, log q̌ = (θ/2 + ε d/2)(l̂ + ε m), the pure dual quaternion
// (0, θ/2 l̂, 0, θ/2 m + d/2 l̂). exp is its inverse, for pure dual quaternions (0, w, 0, u) only:
// exp(0, 0, 0, u) is the translation by 2u.
DualQuaternion log(const DualQuaternion& d);
DualQuaternion exp(const DualQuaternion& xi);
// q̌^t: the screw with angle tθ and displacement t d on the same line (of q̌ / ‖q̌‖). An exact
// integer t with |t| ≤ 64 is computed by repeated products of q̌ itself, as for quaternions.
DualQuaternion pow(const DualQuaternion& d, const Number& t);
// Screw linear interpolation d0 (d0⁻¹ d1)^t, on the shortest path as in slerp (d1 is negated when
// the real parts have ⟨q0, q1⟩ < 0).
DualQuaternion sclerp(const DualQuaternion& d0, const DualQuaternion& d1, const Number& t);
// The standard (distal) Denavit–Hartenberg link Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α): the
// frame of link i in the frame of link i − 1. A chain is the product dh(…) dh(…) … in base-first
// order.
DualQuaternion dh(const Number& theta, const Number& d, const Number& a, const Number& alpha);
// The modified (proximal, Craig's) Denavit–Hartenberg link Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d),
// with α and a those of the link before (α_{i−1}, a_{i−1}). Since Rot_x and Trans_x commute, a
// standard chain dh(θ1, d1, a1, α1) … dh(θn, dn, an, αn) equals
// mdh(0, 0, θ1, d1) mdh(α1, a1, θ2, d2) … mdh(αn−1, an−1, θn, dn) · Trans_x(an) Rot_x(αn).
DualQuaternion mdh(const Number& alpha, const Number& a, const Number& theta, const Number& d);

// ---- the formulas of the lecture's advantages slide (compare() measures them) ----

// R_q(x) for a unit q expanded: t = 2 (v × x), x' = x + a t + v × t (18 mul + 12 add, against 32
// mul + 24 add for the two products of q x q̄).
Vector3 rotate_unit(const Quaternion& q, const Vector3& x);
// The general inverse of a 3×3 matrix by its adjugate (a singular matrix is an error).
Matrix3 inverse(const Matrix3& m);
// Classical Gram–Schmidt on the columns: the orthonormal matrix a drifted rotation matrix is
// renormalised to.
Matrix3 gram_schmidt(const Matrix3& m);

}  // namespace qc::algebra
