// The built-in functions and constants. Each entry states its signature, its definition in the
// document's notation and an example with its printed result; tests/eval runs every example, so
// :help never shows an example that does not hold.
#include "lang/eval/builtins.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/LU>

#include "algebra/rotation.hpp"
#include "lang/eval/session.hpp"
#include "lang/eval/steps.hpp"

namespace qc::lang {

namespace {

using number::NumberError;

// The evaluator has checked every argument against the row's declaration, so a body takes
// std::get of the kinds it declared; these name the common ones.
const Number& scalar(std::span<const Value> args, std::size_t i) { return std::get<Number>(args[i]); }
const Vector3& vector(std::span<const Value> args, std::size_t i) { return std::get<Vector3>(args[i]); }
const std::string& text(std::span<const Value> args, std::size_t i) { return std::get<Text>(args[i]).text; }
// A `rotation`: a quaternion, or a scalar as the real quaternion it stands for (slerp(1, q, t)).
Quaternion rotation(std::span<const Value> args, std::size_t i) { return to_quaternion(args[i]); }
// A `transform`: a dual quaternion, or a scalar or quaternion as (q, 0).
DualQuaternion transform(std::span<const Value> args, std::size_t i) { return to_dual_quaternion(args[i]); }

// A scalar function lifted from number::*.
#define QC_SCALAR(fn) [](std::span<const Value> a, Session&) -> Value { return number::fn(scalar(a, 0)); }

Value conj_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::vector) return Vector3(-std::get<Vector3>(x));
  if (kind_of(x) == Kind::quaternion) return std::get<Quaternion>(x).conj();
  if (kind_of(x) == Kind::dual_quaternion) return std::get<DualQuaternion>(x).conj_combined();
  return x;  // a scalar is its own conjugate
}

Value qconj_fn(std::span<const Value> args, Session& s) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).conj_quaternion();
  return conj_fn(args, s);
}

Value dconj_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).conj_dual();
  return args[0];  // no dual part to negate
}

template <int N>
Eigen::Matrix<Number, N, N> square_matrix(const Matrix& m);

Value inv_fn(std::span<const Value> args, Session&) {
  if (const Matrix* m = std::get_if<Matrix>(&args[0])) {
    if (m->rows() != m->cols() || m->rows() < 2)
      throw TypeError("inv takes a square matrix of 2 to 4 rows, got " + std::to_string(m->rows()) + "×" +
                      std::to_string(m->cols()));
    // Eigen's closed forms for a fixed size (cofactors over the determinant), so that an exact
    // matrix has an exact inverse
    Number det = m->rows() == 2 ? square_matrix<2>(*m).determinant()
                 : m->rows() == 3 ? square_matrix<3>(*m).determinant()
                                  : square_matrix<4>(*m).determinant();
    if (det.is_zero()) throw NumberError("this matrix is singular (its determinant is 0): it has no inverse");
    switch (m->rows()) {
      case 2: return Matrix(square_matrix<2>(*m).inverse());
      case 3: return Matrix(square_matrix<3>(*m).inverse());
      default: return Matrix(square_matrix<4>(*m).inverse());
    }
  }
  return divide(Value(Number::integer(context_of(args[0]), 1)), args[0]);
}

Value fromxyzw_fn(std::span<const Value> args, Session&) {
  return Quaternion::from_components(scalar(args, 3), scalar(args, 0), scalar(args, 1), scalar(args, 2));
}

Value xyzw_fn(std::span<const Value> args, Session&) {
  const Quaternion q = rotation(args, 0);
  const Vector3& v = q.vector();
  return Record{{{"x", v(0)}, {"y", v(1)}, {"z", v(2)}, {"w", q.scalar()}}};
}

Value norm_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::vector) return algebra::norm(std::get<Vector3>(x));
  if (kind_of(x) == Kind::quaternion) return std::get<Quaternion>(x).norm();
  if (kind_of(x) == Kind::dual_quaternion) {
    // the dual number ‖q‖ + ε ⟨q, qε⟩/‖q‖, as the dual quaternion (‖q‖, 0, ⟨q, qε⟩/‖q‖, 0)
    const DualQuaternion& d = std::get<DualQuaternion>(x);
    Number n = d.real().norm();
    if (n.is_zero()) throw NumberError("norm: the real part is zero, so the dual norm is undefined");
    auto r = d.real().components(), e = d.dual().components();
    Number inner = r[0] * e[0] + r[1] * e[1] + r[2] * e[2] + r[3] * e[3];
    return DualQuaternion(Quaternion::real(n), Quaternion::real(inner / n));
  }
  return abs(std::get<Number>(x));
}

Value norm2_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::vector) return algebra::dot(std::get<Vector3>(x), std::get<Vector3>(x));
  if (kind_of(x) == Kind::quaternion) return std::get<Quaternion>(x).norm2();
  return std::get<Number>(x) * std::get<Number>(x);
}

Value unit_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::vector) {
    const Vector3& v = std::get<Vector3>(x);
    Number n = algebra::norm(v);
    if (n.is_zero()) throw NumberError("unit: the zero vector has no direction");
    return Vector3(v / n);
  }
  if (kind_of(x) == Kind::quaternion) return std::get<Quaternion>(x).normalized();
  if (kind_of(x) == Kind::dual_quaternion) {
    const DualQuaternion& d = std::get<DualQuaternion>(x);
    Number n = d.real().norm();
    if (n.is_zero()) throw NumberError("unit: the real part is zero");
    return d / n;
  }
  const Number& s = std::get<Number>(x);
  if (s.is_zero()) throw NumberError("unit: 0 has no direction");
  return Number::integer(s.context(), s.sign());
}

Value dot_fn(std::span<const Value> args, Session&) {
  const Value &a = args[0], &b = args[1];
  if (kind_of(a) == Kind::vector && kind_of(b) == Kind::vector) return algebra::dot(vector(args, 0), vector(args, 1));
  auto p = to_quaternion(a).components(), q = to_quaternion(b).components();
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

Value cross_fn(std::span<const Value> args, Session&) { return cross_product(args[0], args[1]); }

Value rot_fn(std::span<const Value> args, Session&) { return algebra::axis_angle(vector(args, 0), scalar(args, 1)); }

Value trans_fn(std::span<const Value> args, Session&) { return DualQuaternion::translation(vector(args, 0)); }

Value point_fn(std::span<const Value> args, Session&) { return DualQuaternion::point(vector(args, 0)); }

// R, F and matrix agree on a quaternion that is not unit: each gives what its normalised form
// gives, with a warning that says how far its norm is from 1 (once a statement: the events say a
// message once). Off by less than 1e-12, as doubles' rounding leaves a unit quaternion typed with
// 17 digits, there is no warning. R (q x q⁻¹) and matrix (which divides by ‖q‖²) are the same for
// any norm; F's q̌ x̌ q̌̄ is ‖q‖² times the normalised one's, so it divides by ‖q‖² (no root taken,
// so exact input stays cheap). A symbolic quaternion is taken as it is.
bool symbolic(const Quaternion& q) {
  for (const Number& n : q.components())
    if (n.is_symbolic()) return true;
  return false;
}

// ‖q‖², after warning when it is not 1
Number checked_norm2(const Quaternion& q, const char* what) {
  if (symbolic(q)) return Number::integer(q.context(), 1);
  Number n2 = q.norm2();
  if (n2.is_one()) return n2;
  if (n2.is_zero()) throw NumberError("the zero quaternion is not a rotation");
  const double norm = std::sqrt(n2.to_double());
  if (std::abs(norm - 1) > 1e-12) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", norm);
    q.context().events.warn(std::string(what) + ": the quaternion is not unit (‖q‖ = " + text +
                            "); it is used normalised");
  }
  return n2;
}

Value r_fn(std::span<const Value> args, Session&) {
  Quaternion q = rotation(args, 0);
  checked_norm2(q, "R");
  if (kind_of(args[1]) == Kind::vector) return algebra::rotate(q, vector(args, 1));
  return algebra::rotate(q, std::get<Quaternion>(args[1]));
}

Value f_fn(std::span<const Value> args, Session&) {
  DualQuaternion q = transform(args, 0);
  Number n2 = checked_norm2(q.real(), "F");
  DualQuaternion x = kind_of(args[1]) == Kind::vector ? DualQuaternion::point(vector(args, 1))
                                                      : std::get<DualQuaternion>(args[1]);
  DualQuaternion out = algebra::transform(q, x);
  return n2.is_one() ? out : out / n2;
}

Value re_fn(std::span<const Value> args, Session&) { return to_quaternion(args[0]).scalar(); }

Value vec_fn(std::span<const Value> args, Session&) { return to_quaternion(args[0]).vector(); }

Value real_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).real();
  return args[0];
}

Value dual_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).dual();
  return Number::integer(context_of(args[0]), 0);
}

Value atan2_fn(std::span<const Value> args, Session&) { return number::atan2(scalar(args, 0), scalar(args, 1)); }

Value approx_fn(std::span<const Value> args, Session&) { return to_approximate(args[0]); }

// ---- the rotation toolkit ----

template <int N>
Eigen::Matrix<Number, N, N> square_matrix(const Matrix& m) {
  Eigen::Matrix<Number, N, N> out;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) out(r, c) = m(r, c);
  return out;
}

template <typename M>
Matrix language_matrix(const M& m) {
  Matrix out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j);
  return out;
}

Value matrix_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::quaternion) {
    checked_norm2(std::get<Quaternion>(args[0]), "matrix");
    return language_matrix(algebra::rotation_matrix(std::get<Quaternion>(args[0])));
  }
  checked_norm2(std::get<DualQuaternion>(args[0]).real(), "matrix");
  return language_matrix(algebra::homogeneous_matrix(std::get<DualQuaternion>(args[0])));
}

Value frommatrix_fn(std::span<const Value> args, Session&) {
  Matrix m = std::get<Matrix>(args[0]);
  if (m.rows() == 3 && m.cols() == 4) {
    // a 3×4 [R | t] (KITTI's poses): the homogeneous matrix without its last row (0, 0, 0, 1)
    m.conservativeResize(4, 4);
    for (int j = 0; j < 4; ++j) m(3, j) = Number::integer(m(0, 0).context(), j == 3 ? 1 : 0);
  }
  if (m.rows() == 3 && m.cols() == 3) return algebra::from_rotation_matrix(square_matrix<3>(m));
  if (m.rows() == 4 && m.cols() == 4) return algebra::from_homogeneous_matrix(square_matrix<4>(m));
  throw TypeError("frommatrix takes a 3×3, a 4×4 or a 3×4 matrix, got " + std::to_string(m.rows()) + "×" +
                  std::to_string(m.cols()));
}

Value transpose_fn(std::span<const Value> args, Session&) { return Matrix(std::get<Matrix>(args[0]).transpose()); }

Value det_fn(std::span<const Value> args, Session&) {
  const Matrix& m = std::get<Matrix>(args[0]);
  if (m.rows() != m.cols())
    throw TypeError("det takes a square matrix, got " + std::to_string(m.rows()) + "×" + std::to_string(m.cols()));
  // Eigen's closed forms for a fixed size (cofactors, no pivoting), so an exact matrix stays exact
  switch (m.rows()) {
    case 1: return m(0, 0);
    case 2: return square_matrix<2>(m).determinant();
    case 3: return square_matrix<3>(m).determinant();
    default: return square_matrix<4>(m).determinant();
  }
}

Value fromvectors_fn(std::span<const Value> args, Session&) {
  return algebra::from_vectors(vector(args, 0), vector(args, 1));
}
Value lmatrix_fn(std::span<const Value> args, Session&) {
  return language_matrix(algebra::left_matrix(rotation(args, 0)));
}
Value rmatrix_fn(std::span<const Value> args, Session&) {
  return language_matrix(algebra::right_matrix(rotation(args, 0)));
}

Value axis_fn(std::span<const Value> args, Session&) { return algebra::axis(rotation(args, 0)); }
Value angle_fn(std::span<const Value> args, Session& s) {
  return angle_value(algebra::angle(rotation(args, 0)), s.settings.degrees);
}
Value rotvec_fn(std::span<const Value> args, Session& s) {
  return angle_value(algebra::rotvec(rotation(args, 0)), s.settings.degrees);
}
Value fromrotvec_fn(std::span<const Value> args, Session&) { return algebra::from_rotvec(vector(args, 0)); }

Value euler_fn(std::span<const Value> args, Session& s) {
  algebra::EulerAngles e = algebra::euler(rotation(args, 0), text(args, 1));
  return angle_value(algebra::make_vector(e.first, e.second, e.third), s.settings.degrees);
}

Value fromeuler_fn(std::span<const Value> args, Session&) {
  return algebra::from_euler(text(args, 0), scalar(args, 1), scalar(args, 2), scalar(args, 3));
}

Value exp_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::scalar) return algebra::exp(Quaternion::real(scalar(args, 0))).scalar();
  if (kind_of(args[0]) == Kind::dual_quaternion) return algebra::exp(std::get<DualQuaternion>(args[0]));
  return algebra::exp(to_quaternion(args[0]));
}

Value log_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::scalar) {
    if (scalar(args, 0).sign() <= 0) throw NumberError("log of a scalar needs a positive argument");
    return algebra::log(Quaternion::real(scalar(args, 0))).scalar();
  }
  if (kind_of(args[0]) == Kind::dual_quaternion) return algebra::log(std::get<DualQuaternion>(args[0]));
  return algebra::log(to_quaternion(args[0]));
}

Value slerp_fn(std::span<const Value> args, Session&) {
  return algebra::slerp(rotation(args, 0), rotation(args, 1), scalar(args, 2));
}

Value nlerp_fn(std::span<const Value> args, Session&) {
  return algebra::nlerp(rotation(args, 0), rotation(args, 1), scalar(args, 2));
}

Value squad_fn(std::span<const Value> args, Session&) {
  return algebra::squad(rotation(args, 0), rotation(args, 1), rotation(args, 2), rotation(args, 3), scalar(args, 4));
}

Value sclerp_fn(std::span<const Value> args, Session&) {
  return algebra::sclerp(transform(args, 0), transform(args, 1), scalar(args, 2));
}

Value pow_fn(std::span<const Value> args, Session&) { return power(args[0], args[1]); }

Value screw_fn(std::span<const Value> args, Session& s) {
  algebra::Screw sc = algebra::screw(transform(args, 0));
  return Record{{{"axis", sc.axis},
                 {"angle", angle_value(sc.angle, s.settings.degrees)},
                 {"displacement", sc.displacement},
                 {"moment", sc.moment}}};
}

Value dh_fn(std::span<const Value> args, Session&) {
  return algebra::dh(scalar(args, 0), scalar(args, 1), scalar(args, 2), scalar(args, 3));
}

Value mdh_fn(std::span<const Value> args, Session&) {
  return algebra::mdh(scalar(args, 0), scalar(args, 1), scalar(args, 2), scalar(args, 3));
}

// ---- poses as users hold them: a translation and a rotation ----

Value translation_fn(std::span<const Value> args, Session&) {
  const auto m = algebra::homogeneous_matrix(transform(args, 0));
  return algebra::make_vector(m(0, 3), m(1, 3), m(2, 3));
}

Value rotation_fn(std::span<const Value> args, Session&) {
  const Quaternion q = transform(args, 0).real();
  if (q.is_zero()) throw NumberError("a dual quaternion with zero real part is not a rigid motion");
  return q.normalized();
}

// T = trans(t) q: x ↦ R_q(x) + t
Value pose_fn(std::span<const Value> args, Session&) {
  return multiply(Value(DualQuaternion::translation(vector(args, 1))), Value(rotation(args, 0)));
}

// URDF's <origin xyz rpy>: roll, pitch, yaw about the fixed x, y, z axes in that order, so the
// rotation is Rz(yaw) Ry(pitch) Rx(roll), the intrinsic ZYX sequence of yaw, pitch, roll.
Value origin_fn(std::span<const Value> args, Session&) {
  const Vector3& rpy = vector(args, 1);
  Quaternion q = algebra::from_euler("ZYX", rpy(2), rpy(1), rpy(0));
  return multiply(Value(DualQuaternion::translation(vector(args, 0))), Value(q));
}

const BuiltinRow k_parts[] = {
    {"re(q: scalar|vector|quaternion)", "the scalar part a of q = (a, v)", "re((a, v)) = a", "re((1, (2, 3, 4)))", "1",
     re_fn},
    {"vec(q: scalar|vector|quaternion)", "the vector part v of q = (a, v)", "vec((a, v)) = v", "vec((1, (2, 3, 4)))",
     "(2, 3, 4)", vec_fn},
    {"real(q̌: algebraic)", "the real (quaternion) part q of q̌ = q + ε qε", "real(q + ε qε) = q",
     "real((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (2, 3, 4))", real_fn},
    {"dual(q̌: algebraic)", "the dual part qε of q̌ = q + ε qε", "dual(q + ε qε) = qε",
     "dual((1, (2, 3, 4), 5, (6, 7, 8)))", "(5, (6, 7, 8))", dual_fn},
    {"conj(x: algebraic)",
     "conjugate; of a dual quaternion the document's combined conjugate (a, −v, −aε, vε), which is not its inverse "
     "(other libraries' conjugate of a unit one is qconj; the transform's inverse is inv)",
     "q̄ = (a, −v); q̌̄ = (a, −v, −aε, vε)", "conj((1, 0, 0, (3, 1, 0)))", "(1, 0, 0, (3, 1, 0))", conj_fn,
     SpecialForm::none, steps::conj},
    {"qconj(x: algebraic)", "quaternion conjugate of both parts of a dual quaternion", "(q, qε) ↦ (q̄, q̄ε)",
     "qconj((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (-2, -3, -4), 5, (-6, -7, -8))", qconj_fn, SpecialForm::none,
     steps::qconj},
    {"dconj(x: algebraic)", "dual conjugate: negates the dual part", "(q, qε) ↦ (q, −qε)",
     "dconj((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (2, 3, 4), -5, (-6, -7, -8))", dconj_fn, SpecialForm::none,
     steps::dconj},
};

const BuiltinRow k_products[] = {
    {"norm(x: algebraic)", "norm ‖x‖; of a dual quaternion the dual number ‖q‖ + ε⟨q, qε⟩/‖q‖", "‖q‖ = √(a² + ⟨v, v⟩)",
     "norm((1, (1, 1, 1)))", "2", norm_fn, SpecialForm::none, steps::norm},
    {"norm2(x: scalar|vector|quaternion)", "squared norm ‖x‖² (stays rational for rational input)",
     "‖q‖² = a² + ⟨v, v⟩", "norm2((1, (2, 3, 4)))", "30", norm2_fn, SpecialForm::none, steps::norm2},
    {"unit(x: algebraic)", "x divided by its norm (a dual quaternion by its real part's norm)", "q / ‖q‖",
     "unit([3, 0, 4])", "(3/5, 0, 4/5)", unit_fn, SpecialForm::none, steps::unit},
    {"inv(x: algebraic|matrix)",
     "inverse; of a dual quaternion the transform's inverse (real part not 0); of a square matrix, its inverse",
     "q⁻¹ = q̄ / ‖q‖²; (q + ε qε)⁻¹ = q⁻¹ − ε q⁻¹ qε q⁻¹", "inv(1 + i)", "(1/2, (-1/2, 0, 0))", inv_fn,
     SpecialForm::none, steps::inv},
    {"dot(a: scalar|vector|quaternion, b: scalar|vector|quaternion)", "inner product of two vectors or two quaternions",
     "⟨v, u⟩", "dot([1, 2, 3], [4, 5, 6])", "32", dot_fn, SpecialForm::none, steps::dot},
    {"cross(a: vector|quaternion, b: vector|quaternion)",
     "cross product of two vectors or pure quaternions (also written a × b)", "v × u", "cross([1, 0, 0], [0, 1, 0])",
     "(0, 0, 1)", cross_fn, SpecialForm::none, steps::cross},
};

const BuiltinRow k_rotations[] = {
    {"rot(axis: vector, θ: scalar)", "the unit quaternion rotating by θ about axis (normalised)",
     "q = (cos(θ/2), sin(θ/2) v̂)", "rot([0, 0, 1], π/2)", "(1/√2, (0, 0, 1/√2))", rot_fn, SpecialForm::none,
     steps::rot},
    {"R(q: rotation, x: vector|quaternion)", "rotation of x (a vector or a quaternion) by q; returns x's kind",
     "R_q(x) = q x q⁻¹", "R(rot([0, 0, 1], π/2), [1, 0, 0])", "(0, 1, 0)", r_fn, SpecialForm::none, steps::rotate},
    {"axis(q: rotation)", "the unit rotation axis of q (the identity: (1, 0, 0))", "v̂ of q = (cos θ/2, sin θ/2 v̂)",
     "axis(rot([0, 0, 2], π/2))", "(0, 0, 1)", axis_fn},
    {"angle(q: rotation)", "the rotation angle of q, in [0, π]", "θ of q = (cos θ/2, sin θ/2 v̂)",
     "angle(rot([0, 0, 1], π/2))", "π/2", angle_fn},
    {"rotvec(q: rotation)", "the rotation vector θ v̂", "θ v̂", "rotvec(rot([0, 0, 1], π/2))", "(0, 0, π/2)", rotvec_fn},
    {"fromrotvec(v: vector)", "the unit quaternion turning by ‖v‖ about v", "rot(v, ‖v‖)", "fromrotvec([0, 0, π/2])",
     "(1/√2, (0, 0, 1/√2))", fromrotvec_fn},
    {"fromvectors(u: vector, v: vector)",
     "the shortest rotation taking the direction of u to that of v; against u, a half turn (see :help fromvectors)",
     "q = unit((‖u‖ ‖v‖ + ⟨u, v⟩, u × v))", "fromvectors([1, 0, 0], [0, 1, 0])", "(1/√2, (0, 0, 1/√2))", fromvectors_fn,
     SpecialForm::none, steps::fromvectors},
    {"fromxyzw(x: scalar, y: scalar, z: scalar, w: scalar)",
     "the quaternion of scalar-last components (ROS, SciPy, Eigen's coeffs())", "w + x i + y j + z k",
     "fromxyzw(0, 0, 1, 0)", "(0, (0, 0, 1))", fromxyzw_fn},
    {"xyzw(q: rotation)", "the components of q scalar-last, as a record", "(x, y, z, w) of q = (w, (x, y, z))",
     "xyzw((1, (2, 3, 4)))", "(x: 2, y: 3, z: 4, w: 1)", xyzw_fn},
    {"euler(q: rotation, seq: string)", "Euler angles of q for a sequence: upper case intrinsic, lower case extrinsic",
     "q = fromeuler(s, a, b, c)", "euler(fromeuler(\"ZYX\", π/2, π/6, π/3), \"ZYX\")", "(π/2, π/6, π/3)", euler_fn,
     SpecialForm::none, steps::euler},
    {"fromeuler(seq: string, a: scalar, b: scalar, c: scalar)",
     "the quaternion of Euler angles a, b, c about a sequence of axes", "intrinsic ZYX: rot(z, a) rot(y, b) rot(x, c)",
     "fromeuler(\"ZYX\", π/2, 0, 0)", "(1/√2, (0, 0, 1/√2))", fromeuler_fn},
};

const BuiltinRow k_motions[] = {
    {"trans(T: vector)", "the dual quaternion translating by T", "q̌_T = (1, 0, 0, T/2)", "trans([0, 2, 4])",
     "(1, 0, 0, (0, 1, 2))", trans_fn, SpecialForm::none, steps::trans},
    {"point(x: vector)", "the point x as a dual quaternion", "x̌ = (1, 0, 0, x)", "point([3, 1, 0])",
     "(1, 0, 0, (3, 1, 0))", point_fn, SpecialForm::none, steps::point},
    {"F(q̌: transform, x: vector|dual)", "the dual-quaternion transform of a point x (vector or dual quaternion)",
     "F_q̌(x̌) = q̌ x̌ q̌̄", "F(trans([0, 2, 4]), [3, 1, 0])", "(1, 0, 0, (3, 3, 4))", f_fn, SpecialForm::none,
     steps::transform},
    {"translation(T: transform)", "the translation t of a pose T = trans(t) q (of a non-unit one too)",
     "t = 2 qε q̄ / ‖q‖²", "translation(trans([1, 2, 3]) * rot([0, 0, 1], π/2))", "(1, 2, 3)", translation_fn},
    {"rotation(T: transform)", "the unit rotation q of a pose T = trans(t) q", "q / ‖q‖",
     "rotation(trans([1, 2, 3]) * rot([0, 0, 1], π/2))", "(1/√2, (0, 0, 1/√2))", rotation_fn},
    {"pose(q: rotation, t: vector)", "the pose that rotates by q, then translates by t", "trans(t) q",
     "pose(rot([0, 0, 1], π/2), [1, 2, 3])", "(1/√2, (0, 0, 1/√2), -3√2/4, (3√2/4, √2/4, 3√2/4))", pose_fn},
    {"origin(xyz: vector, rpy: vector)",
     "a URDF <origin xyz rpy>: roll, pitch, yaw about the fixed x, y, z axes, then the translation xyz",
     "trans(xyz) rot(z, yaw) rot(y, pitch) rot(x, roll)", "matrix(origin([1, 2, 3], [π/2, 0, π/2]))",
     "[[0, 0, 1, 1],\n [1, 0, 0, 2],\n [0, 1, 0, 3],\n [0, 0, 0, 1]]", origin_fn},
    {"screw(q̌: transform)", "the screw of a dual quaternion: axis, angle, displacement along the axis, moment",
     "q̌ = cos(θ̂/2) + sin(θ̂/2)(l̂ + ε m), θ̂ = θ + ε d", "screw(rot([0, 0, 1], π/2) * trans([0, 0, 2]))",
     "(axis: (0, 0, 1), angle: π/2, displacement: 2, moment: (0, 0, 0))", screw_fn},
    {"dh(θ: scalar, d: scalar, a: scalar, α: scalar)", "one Denavit–Hartenberg link (standard convention)",
     "Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)", "dh(π/2, 0, 1, 0)", "(1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))",
     dh_fn, SpecialForm::none, steps::dh},
    {"mdh(α: scalar, a: scalar, θ: scalar, d: scalar)",
     "one Denavit–Hartenberg link, modified (Craig) convention: α, a of the link before",
     "Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)", "mdh(π/2, 1, 0, 0)", "(1/√2, (1/√2, 0, 0), -1/(2√2), (1/(2√2), 0, 0))",
     mdh_fn, SpecialForm::none, steps::mdh},
};

const BuiltinRow k_matrices[] = {
    {"matrix(q: quaternion|dual)", "the 3×3 rotation matrix of q, or the 4×4 homogeneous matrix of a dual quaternion",
     "R x = q x q⁻¹", "matrix(rot([0, 0, 1], π/2))", "[[0, -1, 0],\n [1, 0, 0],\n [0, 0, 1]]", matrix_fn,
     SpecialForm::none, steps::matrix},
    {"frommatrix(M: matrix)", "the unit quaternion of a 3×3 rotation matrix (dual quaternion of a 4×4 or a 3×4)",
     "inverse of matrix", "frommatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])", "(1/√2, (0, 0, 1/√2))", frommatrix_fn},
    {"transpose(M: matrix)", "the transposed matrix", "Mᵀ", "transpose([[1, 2], [3, 4]])", "[[1, 3],\n [2, 4]]",
     transpose_fn},
    {"lmatrix(p: rotation)", "the 4×4 left product matrix of p: p q = lmatrix(p) q, q as the column (a, b, c, d)",
     "L(p) = [[a, −b, −c, −d], [b, a, −d, c], [c, d, a, −b], [d, −c, b, a]]", "lmatrix((1, (2, 3, 4)))",
     "[[1, -2, -3, -4],\n [2, 1, -4, 3],\n [3, 4, 1, -2],\n [4, -3, 2, 1]]", lmatrix_fn, SpecialForm::none,
     steps::lmatrix},
    {"rmatrix(q: rotation)", "the 4×4 right product matrix of q: p q = rmatrix(q) p, p as the column (a, b, c, d)",
     "R(q) = [[a, −b, −c, −d], [b, a, d, −c], [c, −d, a, b], [d, c, −b, a]]", "rmatrix((1, (2, 3, 4)))",
     "[[1, -2, -3, -4],\n [2, 1, 4, -3],\n [3, -4, 1, 2],\n [4, 3, -2, 1]]", rmatrix_fn, SpecialForm::none,
     steps::rmatrix},
    {"det(M: matrix)", "the determinant of a square matrix", "det M", "det([[1, 2], [3, 4]])", "-2", det_fn},
};

const BuiltinRow k_interpolation[] = {
    {"exp(q: algebraic)", "exponential; exact when the scalar part is 0; of a pure dual quaternion, a screw",
     "exp((a, v)) = exp(a) (cos ‖v‖, sin ‖v‖ v̂)", "exp((0, [0, 0, π/2]))", "(0, (0, 0, 1))", exp_fn, SpecialForm::none,
     steps::exp},
    {"log(q: algebraic)", "logarithm; exact when ‖q‖ = 1; of a unit dual quaternion, (θ/2 + ε d/2)(l̂ + ε m)",
     "log q = (ln ‖q‖, acos(a/‖q‖) v̂)", "log(k)", "(0, (0, 0, π/2))", log_fn, SpecialForm::none, steps::log},
    {"pow(x: algebraic, t: scalar|quaternion)",
     "x to the power t, the function form of x^t; a quaternion t: exp(log(x) t)", "xᵗ", "pow(rot([0, 0, 1], π/2), 1/2)",
     "(√(2+√2)/2, (0, 0, √(2-√2)/2))", pow_fn},
    {"slerp(q0: rotation, q1: rotation, t: scalar)", "spherical interpolation on the shorter arc", "q0 (q0⁻¹ q1)ᵗ",
     "slerp(1, rot([0, 0, 1], π/2), 1/2)", "(√(2+√2)/2, (0, 0, √(2-√2)/2))", slerp_fn, SpecialForm::none, steps::slerp},
    {"nlerp(q0: rotation, q1: rotation, t: scalar)", "normalised linear interpolation on the shorter arc",
     "unit((1 − t) q0 + t q1)", "nlerp(1, k, 1/2)", "(1/√2, (0, 0, 1/√2))", nlerp_fn},
    {"squad(q0: rotation, q1: rotation, s0: rotation, s1: rotation, t: scalar)",
     "spherical quadrangle interpolation (Shoemake)", "slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t))",
     "squad(1, k, 1, k, 1)", "(0, (0, 0, 1))", squad_fn},
    {"sclerp(q̌0: transform, q̌1: transform, t: scalar)", "screw linear interpolation of unit dual quaternions",
     "q̌0 (q̌0⁻¹ q̌1)ᵗ", "sclerp(trans([0, 0, 0]), trans([2, 4, 6]), 1/2)", "(1, 0, 0, (1/2, 1, 3/2))", sclerp_fn},
};

const BuiltinRow k_scalars[] = {
    {"sqrt(x: scalar)", "square root of a scalar x ≥ 0 (also written √x)", "√x", "sqrt(8)", "2√2", QC_SCALAR(sqrt)},
    {"sin(x: scalar)", "sine; exact at rational multiples of π", "sin x", "sin(π/6)", "1/2", QC_SCALAR(sin)},
    {"cos(x: scalar)", "cosine; exact at rational multiples of π", "cos x", "cos(π/4)", "1/√2", QC_SCALAR(cos)},
    {"tan(x: scalar)", "tangent; exact at rational multiples of π", "tan x", "tan(π/3)", "√3", QC_SCALAR(tan)},
    {"asin(x: scalar)", "inverse sine, in [−π/2, π/2]", "asin x", "asin(1/2)", "π/6", QC_SCALAR(asin)},
    {"acos(x: scalar)", "inverse cosine, in [0, π]", "acos x", "acos(-1/2)", "2π/3", QC_SCALAR(acos)},
    {"atan(x: scalar)", "inverse tangent, in (−π/2, π/2)", "atan x", "atan(1)", "π/4", QC_SCALAR(atan)},
    {"atan2(y: scalar, x: scalar)", "the angle of the point (x, y), in (−π, π]", "atan2(y, x)", "atan2(1, -1)", "3π/4",
     atan2_fn},
    {"approx(x: algebraic|matrix|record)", "x with every component as a decimal approximation", "x ≈ …", "approx(1/3)",
     "≈0.333333333333333", approx_fn},
};

Value make_pi(Session& s) { return Number::pi(s.context); }
Value make_deg(Session& s) { return Number::pi(s.context) / Number::integer(s.context, 180); }
Value unit_quaternion(Session& s, int axis) {
  Vector3 v = algebra::zero_vector(s.context);
  v(axis) = Number::integer(s.context, 1);
  return Quaternion::pure(std::move(v));
}
Value make_eps(Session& s) {
  Quaternion zero = Quaternion::real(Number::integer(s.context, 0));
  return DualQuaternion(zero, Quaternion::one(s.context));
}

const Constant k_constants[] = {
    {"pi", "π, exact", make_pi},
    {"π", "π, exact", make_pi},
    {"i", "the quaternion unit i = (0, (1, 0, 0))", [](Session& s) { return unit_quaternion(s, 0); }},
    {"j", "the quaternion unit j = (0, (0, 1, 0))", [](Session& s) { return unit_quaternion(s, 1); }},
    {"k", "the quaternion unit k = (0, (0, 0, 1))", [](Session& s) { return unit_quaternion(s, 2); }},
    {"eps", "the dual unit ε, ε² = 0", make_eps},
    {"ε", "the dual unit ε, ε² = 0", make_eps},
    {"deg", "one degree, π/180 (90deg = 90° = π/2)", make_deg},
};

const BuiltinLibrary k_libraries[] = {
    {Library::parts, "Parts and conjugates", k_parts},
    {Library::products, "Norms, inverse and products", k_products},
    {Library::rotations, "Rotations", k_rotations},
    {Library::motions, "Rigid motions and robot links", k_motions},
    {Library::matrices, "Matrices", k_matrices},
    {Library::interpolation, "Exponential and interpolation", k_interpolation},
    {Library::scalars, "Scalar functions", k_scalars},
    {Library::symbols, "Symbols", symbol_builtins()},
    {Library::teaching, "Teaching", teaching_builtins()},
    {Library::pictures, "Pictures", picture_builtins()},
};

constexpr std::string_view k_euler_sequences[] = {
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
};

}  // namespace

std::span<const BuiltinLibrary> builtin_libraries() { return k_libraries; }
std::span<const std::string_view> euler_sequences() { return k_euler_sequences; }
std::span<const Constant> constants() { return k_constants; }

std::string kinds_text(KindSet set) {
  std::vector<std::string> names;
  for (unsigned k = 0; k <= static_cast<unsigned>(Kind::degrees); ++k)
    if ((set & (1u << k)) != 0) names.push_back(a_kind(static_cast<Kind>(k)));
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

namespace {

// The words of a declaration's kinds (the comment on BuiltinRow).
KindSet kind_word(std::string_view word) {
  constexpr KindSet scalar = kinds(Kind::scalar), vector = kinds(Kind::vector), quaternion = kinds(Kind::quaternion),
                    dual = kinds(Kind::dual_quaternion);
  if (word == "scalar") return scalar;
  if (word == "vector") return vector;
  if (word == "quaternion") return quaternion;
  if (word == "dual") return dual;
  if (word == "matrix") return kinds(Kind::matrix);
  if (word == "string") return kinds(Kind::text);
  if (word == "record") return kinds(Kind::record);
  if (word == "bool") return kinds(Kind::boolean);
  if (word == "rotation") return scalar | quaternion;
  if (word == "transform") return scalar | quaternion | dual;
  if (word == "algebraic") return scalar | vector | quaternion | dual;
  // every kind a value can have once the evaluator has decayed it (no Degrees)
  if (word == "any") return (kinds(Kind::degrees) - 1);
  return 0;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

Builtin declare(const BuiltinRow& row, std::string_view library) {
  std::string_view d = row.declaration;
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("built-in declaration '" + std::string(d) + "': " + why);
  };
  std::size_t open = d.find('(');
  if (open == std::string_view::npos || open == 0 || d.back() != ')') throw bad("not of the form name(params)");
  Builtin b;
  b.name = std::string(d.substr(0, open));
  b.library = library;
  b.summary = row.summary;
  b.definition = row.definition;
  b.example = row.example;
  b.result = row.result;
  b.call = row.call;
  b.form = row.form;
  b.steps = row.steps;
  std::string_view list = d.substr(open + 1, d.size() - open - 2);
  b.signature = b.name + "(";
  while (!trim(list).empty()) {
    std::size_t comma = list.find(',');
    std::string_view item = trim(list.substr(0, comma));
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    std::size_t colon = item.find(':');
    if (colon == std::string_view::npos) throw bad("parameter '" + std::string(item) + "' has no kinds");
    Parameter p;
    std::string_view name = trim(item.substr(0, colon));
    if (name.ends_with("=...")) {
      p.variadic = p.bindings = true;
      name.remove_suffix(4);
    } else if (name.ends_with("...")) {
      p.variadic = true;
      name.remove_suffix(3);
    } else if (name.ends_with("?")) {
      p.optional = true;
      name.remove_suffix(1);
    }
    if (name.empty()) throw bad("a parameter has no name");
    p.name = std::string(name);
    for (std::string_view words = trim(item.substr(colon + 1)); !words.empty();) {
      std::size_t bar = words.find('|');
      std::string_view word = trim(words.substr(0, bar));
      KindSet k = kind_word(word);
      if (k == 0) throw bad("unknown kind '" + std::string(word) + "'");
      p.accepts |= k;
      words = bar == std::string_view::npos ? std::string_view{} : words.substr(bar + 1);
    }
    if (!b.params.empty() && b.params.back().variadic) throw bad("a parameter follows the variadic one");
    if (!b.params.empty() && b.params.back().optional && !p.optional && !p.variadic)
      throw bad("a required parameter follows an optional one");
    b.signature += (b.params.empty() ? "" : ", ") + p.name + (p.variadic ? ", …" : "");
    b.params.push_back(std::move(p));
  }
  b.signature += ")";
  if (b.params.empty()) throw bad("a built-in takes at least one parameter");
  for (const Parameter& p : b.params) {
    if (!p.optional && !p.variadic) ++b.min_args;
    b.max_args = p.variadic ? Builtin::k_unbounded : b.max_args + 1;
  }
  return b;
}

std::span<const Builtin> builtins() {
  static const std::vector<Builtin> registry = [] {
    std::vector<Builtin> all;
    for (const BuiltinLibrary& library : k_libraries)
      for (const BuiltinRow& row : library.rows) {
        Builtin b = declare(row, library.title);
        b.topic = library.id;
        for (const Builtin& other : all)
          if (other.name == b.name) throw std::invalid_argument("built-in '" + b.name + "' is declared twice");
        all.push_back(std::move(b));
      }
    return all;
  }();
  return registry;
}

const Builtin* find_builtin(std::string_view name) {
  for (const auto& b : builtins())
    if (b.name == name) return &b;
  return nullptr;
}

const Constant* find_constant(std::string_view name) {
  for (const auto& c : k_constants)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace qc::lang
