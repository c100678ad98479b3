// The built-in functions and constants. Each entry states its signature, its definition in the
// document's notation and an example with its printed result; tests/eval runs every example, so
// :help never shows an example that does not hold.
#include "lang/eval/builtins.hpp"

#include <algorithm>
#include <array>

#include "algebra/rotation.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

namespace {

using number::NumberError;

// Argument i of fn as a T, or the error "fn: what must be EXPECTED, got a …".
template <typename T>
const T& typed_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what,
                   std::string_view expected) {
  if (!std::holds_alternative<T>(args[i]))
    throw TypeError(std::string(fn) + ": " + std::string(what) + " must be " + std::string(expected) + ", got " +
                    a_kind(args[i]));
  return std::get<T>(args[i]);
}

const Number& scalar_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what) {
  return typed_arg<Number>(args, i, fn, what, "a scalar");
}

const Vector3& vector_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what) {
  return typed_arg<Vector3>(args, i, fn, what, "a vector");
}

// The error of a function of the quaternion algebra given a matrix or a string.
TypeError not_algebraic(std::string_view fn, const Value& x) {
  return TypeError(std::string(fn) + " takes a scalar, vector, quaternion or dual quaternion, got " + a_kind(x));
}

// A scalar function lifted from number::*.
template <Number (*F)(const Number&)>
Value scalar_fn(std::span<const Value> args, Session&, std::string_view name) {
  return F(scalar_arg(args, 0, name, "the argument"));
}

#define QC_SCALAR(fn)                                                                         \
  [](std::span<const Value> a, Session& s) -> Value { return scalar_fn<number::fn>(a, s, #fn); }

Value conj_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  switch (kind_of(x)) {
    case Kind::scalar: return x;
    case Kind::vector: return Vector3(-std::get<Vector3>(x));
    case Kind::quaternion: return std::get<Quaternion>(x).conj();
    case Kind::dual_quaternion: return std::get<DualQuaternion>(x).conj_combined();
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw not_algebraic("conj", x);
}

Value qconj_fn(std::span<const Value> args, Session& s) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).conj_quaternion();
  return conj_fn(args, s);
}

Value dconj_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::dual_quaternion) return std::get<DualQuaternion>(args[0]).conj_dual();
  if (kind_of(args[0]) >= Kind::matrix) throw not_algebraic("dconj", args[0]);
  return args[0];  // no dual part to negate
}

Value inv_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) >= Kind::matrix) throw not_algebraic("inv", args[0]);
  return divide(Value(Number::integer(context_of(args[0]), 1)), args[0]);
}

Value norm_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  switch (kind_of(x)) {
    case Kind::scalar: return abs(std::get<Number>(x));
    case Kind::vector: {
      const Vector3& v = std::get<Vector3>(x);
      return sqrt(algebra::dot(v, v));
    }
    case Kind::quaternion: return std::get<Quaternion>(x).norm();
    case Kind::dual_quaternion: {
      // the dual number ‖q‖ + ε ⟨q, qε⟩/‖q‖, as the dual quaternion (‖q‖, 0, ⟨q, qε⟩/‖q‖, 0)
      const DualQuaternion& d = std::get<DualQuaternion>(x);
      Number n = d.real().norm();
      if (n.is_zero()) throw NumberError("norm: the real part is zero, so the dual norm is undefined");
      auto r = d.real().components(), e = d.dual().components();
      Number inner = r[0] * e[0] + r[1] * e[1] + r[2] * e[2] + r[3] * e[3];
      return DualQuaternion(Quaternion::real(n), Quaternion::real(inner / n));
    }
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw not_algebraic("norm", x);
}

Value norm2_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  switch (kind_of(x)) {
    case Kind::scalar: return std::get<Number>(x) * std::get<Number>(x);
    case Kind::vector: return algebra::dot(std::get<Vector3>(x), std::get<Vector3>(x));
    case Kind::quaternion: return std::get<Quaternion>(x).norm2();
    case Kind::dual_quaternion:
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw TypeError("norm2 takes a scalar, vector or quaternion, got " + a_kind(x));
}

Value unit_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  switch (kind_of(x)) {
    case Kind::scalar: {
      const Number& s = std::get<Number>(x);
      if (s.is_zero()) throw NumberError("unit: 0 has no direction");
      return Number::integer(s.context(), s.sign());
    }
    case Kind::vector: {
      const Vector3& v = std::get<Vector3>(x);
      Number n = sqrt(algebra::dot(v, v));
      if (n.is_zero()) throw NumberError("unit: the zero vector has no direction");
      return Vector3(v / n);
    }
    case Kind::quaternion: return std::get<Quaternion>(x).normalized();
    case Kind::dual_quaternion: {
      const DualQuaternion& d = std::get<DualQuaternion>(x);
      Number n = d.real().norm();
      if (n.is_zero()) throw NumberError("unit: the real part is zero");
      return d / n;
    }
    case Kind::matrix:
    case Kind::text:
    case Kind::record:
    case Kind::boolean:
    case Kind::degrees: break;
  }
  throw not_algebraic("unit", x);
}

Value dot_fn(std::span<const Value> args, Session&) {
  const Value &a = args[0], &b = args[1];
  if (kind_of(a) == Kind::vector && kind_of(b) == Kind::vector)
    return algebra::dot(std::get<Vector3>(a), std::get<Vector3>(b));
  if (kind_of(a) == Kind::dual_quaternion || kind_of(b) == Kind::dual_quaternion)
    throw TypeError("dot takes two vectors or two quaternions, got " + a_kind(a) + " and " + a_kind(b));
  auto p = to_quaternion(a).components(), q = to_quaternion(b).components();
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

Value cross_fn(std::span<const Value> args, Session&) { return cross_product(args[0], args[1]); }

Value rot_fn(std::span<const Value> args, Session&) {
  return algebra::axis_angle(vector_arg(args, 0, "rot", "the axis"), scalar_arg(args, 1, "rot", "the angle"));
}

Value trans_fn(std::span<const Value> args, Session&) {
  return DualQuaternion::translation(vector_arg(args, 0, "trans", "the translation"));
}

Value point_fn(std::span<const Value> args, Session&) {
  return DualQuaternion::point(vector_arg(args, 0, "point", "the point"));
}

Value r_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) != Kind::quaternion && kind_of(args[0]) != Kind::scalar)
    throw TypeError("R: the rotation must be a quaternion, got " + a_kind(args[0]));
  Quaternion q = to_quaternion(args[0]);
  switch (kind_of(args[1])) {
    case Kind::vector: return algebra::rotate(q, std::get<Vector3>(args[1]));
    case Kind::quaternion: return algebra::rotate(q, std::get<Quaternion>(args[1]));
    default: break;
  }
  throw TypeError("R: x must be a vector or a quaternion, got " + a_kind(args[1]));
}

Value f_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::vector)
    throw TypeError("F: the transform must be a dual quaternion or a quaternion, got a vector");
  DualQuaternion q = to_dual_quaternion(args[0]);
  const Value& x = args[1];
  if (kind_of(x) == Kind::vector) return algebra::transform(q, DualQuaternion::point(std::get<Vector3>(x)));
  if (kind_of(x) == Kind::dual_quaternion) return algebra::transform(q, std::get<DualQuaternion>(x));
  throw TypeError("F: x must be a vector (a point) or a dual quaternion, got " + a_kind(x));
}

Value re_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::dual_quaternion)
    throw TypeError("re takes a scalar, vector or quaternion, got a dual quaternion (real() gives its quaternion part)");
  return to_quaternion(x).scalar();
}

Value vec_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) == Kind::dual_quaternion)
    throw TypeError("vec takes a scalar, vector or quaternion, got a dual quaternion (real() gives its quaternion part)");
  return to_quaternion(x).vector();
}

Value real_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) >= Kind::matrix) throw not_algebraic("real", x);
  if (kind_of(x) == Kind::dual_quaternion) return std::get<DualQuaternion>(x).real();
  return x;
}

Value dual_fn(std::span<const Value> args, Session&) {
  const Value& x = args[0];
  if (kind_of(x) >= Kind::matrix) throw not_algebraic("dual", x);
  if (kind_of(x) == Kind::dual_quaternion) return std::get<DualQuaternion>(x).dual();
  return Number::integer(context_of(x), 0);
}

Value atan2_fn(std::span<const Value> args, Session&) {
  return number::atan2(scalar_arg(args, 0, "atan2", "y"), scalar_arg(args, 1, "atan2", "x"));
}

Value approx_fn(std::span<const Value> args, Session&) { return to_approximate(args[0]); }

// ---- the rotation toolkit ----

// A quaternion argument; a scalar is the real quaternion it stands for (slerp(1, q, t)).
Quaternion quaternion_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what) {
  if (kind_of(args[i]) == Kind::scalar) return Quaternion::real(std::get<Number>(args[i]));
  return typed_arg<Quaternion>(args, i, fn, what, "a quaternion");
}

// A dual quaternion, or a scalar or quaternion promoted to one (q, 0), as quaternion_arg promotes.
DualQuaternion dual_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what) {
  Kind k = kind_of(args[i]);
  if (k == Kind::scalar || k == Kind::quaternion) return to_dual_quaternion(args[i]);
  return typed_arg<DualQuaternion>(args, i, fn, what, "a dual quaternion");
}

const std::string& text_arg(std::span<const Value> args, std::size_t i, std::string_view fn, std::string_view what) {
  return typed_arg<Text>(args, i, fn, what, "a string such as \"ZYX\"").text;
}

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
  if (kind_of(args[0]) == Kind::quaternion) return language_matrix(algebra::rotation_matrix(std::get<Quaternion>(args[0])));
  if (kind_of(args[0]) == Kind::dual_quaternion)
    return language_matrix(algebra::homogeneous_matrix(std::get<DualQuaternion>(args[0])));
  throw TypeError("matrix takes a quaternion or a dual quaternion, got " + a_kind(args[0]));
}

Value frommatrix_fn(std::span<const Value> args, Session& s) {
  if (kind_of(args[0]) != Kind::matrix) throw TypeError("frommatrix takes a matrix, got " + a_kind(args[0]));
  const Matrix& m = std::get<Matrix>(args[0]);
  double corrected = 0.0;
  auto note = [&](Value v) {
    if (corrected > algebra::k_rotation_tolerance)
      s.warnings.push_back("frommatrix: the matrix is " + algebra::short_decimal(corrected) +
                           " away from a rotation; it is read as the rotation it approximates");
    return v;
  };
  if (m.rows() == 3 && m.cols() == 3) return note(algebra::from_rotation_matrix(square_matrix<3>(m), &corrected));
  if (m.rows() == 4 && m.cols() == 4) return note(algebra::from_homogeneous_matrix(square_matrix<4>(m), &corrected));
  throw TypeError("frommatrix takes a 3×3 or a 4×4 matrix, got " + std::to_string(m.rows()) + "×" + std::to_string(m.cols()));
}

Value transpose_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) != Kind::matrix) throw TypeError("transpose takes a matrix, got " + a_kind(args[0]));
  return Matrix(std::get<Matrix>(args[0]).transpose());
}

// Laplace expansion along the first row: at most 4×4, and exact.
Number determinant(const Matrix& m) {
  if (m.rows() == 1) return m(0, 0);
  Number sum = m(0, 0).zero();
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    Matrix minor(m.rows() - 1, m.cols() - 1);
    for (Eigen::Index r = 1; r < m.rows(); ++r)
      for (Eigen::Index k = 0, j = 0; k < m.cols(); ++k)
        if (k != c) minor(r - 1, j++) = m(r, k);
    Number term = m(0, c) * determinant(minor);
    sum = c % 2 == 0 ? sum + term : sum - term;
  }
  return sum;
}

Value det_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) != Kind::matrix) throw TypeError("det takes a matrix, got " + a_kind(args[0]));
  const Matrix& m = std::get<Matrix>(args[0]);
  if (m.rows() != m.cols()) throw TypeError("det takes a square matrix, got " + std::to_string(m.rows()) + "×" + std::to_string(m.cols()));
  return determinant(m);
}

Value axis_fn(std::span<const Value> args, Session&) { return algebra::axis(quaternion_arg(args, 0, "axis", "q")); }
Value angle_fn(std::span<const Value> args, Session& s) {
  return angle_value(algebra::angle(quaternion_arg(args, 0, "angle", "q")), s.settings.degrees);
}
Value rotvec_fn(std::span<const Value> args, Session& s) {
  return angle_value(algebra::rotvec(quaternion_arg(args, 0, "rotvec", "q")), s.settings.degrees);
}
Value fromrotvec_fn(std::span<const Value> args, Session&) {
  return algebra::from_rotvec(vector_arg(args, 0, "fromrotvec", "v"));
}

Value euler_fn(std::span<const Value> args, Session& s) {
  algebra::EulerAngles e = algebra::euler(quaternion_arg(args, 0, "euler", "q"), text_arg(args, 1, "euler", "the sequence"));
  if (e.gimbal_lock)
    s.warnings.push_back(
        "gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is "
        "determined; the third angle is set to 0");
  return angle_value(algebra::make_vector(e.first, e.second, e.third), s.settings.degrees);
}

Value fromeuler_fn(std::span<const Value> args, Session&) {
  return algebra::from_euler(text_arg(args, 0, "fromeuler", "the sequence"), scalar_arg(args, 1, "fromeuler", "a"),
                             scalar_arg(args, 2, "fromeuler", "b"), scalar_arg(args, 3, "fromeuler", "c"));
}

Value exp_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::scalar) return algebra::exp(Quaternion::real(std::get<Number>(args[0]))).scalar();
  if (kind_of(args[0]) == Kind::dual_quaternion) return algebra::exp(std::get<DualQuaternion>(args[0]));
  return algebra::exp(to_quaternion(args[0]));
}

Value log_fn(std::span<const Value> args, Session&) {
  if (kind_of(args[0]) == Kind::scalar) {
    if (std::get<Number>(args[0]).sign() <= 0) throw NumberError("log of a scalar needs a positive argument");
    return algebra::log(Quaternion::real(std::get<Number>(args[0]))).scalar();
  }
  if (kind_of(args[0]) == Kind::dual_quaternion) return algebra::log(std::get<DualQuaternion>(args[0]));
  return algebra::log(to_quaternion(args[0]));
}

Value slerp_fn(std::span<const Value> args, Session&) {
  return algebra::slerp(quaternion_arg(args, 0, "slerp", "q0"), quaternion_arg(args, 1, "slerp", "q1"),
                        scalar_arg(args, 2, "slerp", "t"));
}

Value nlerp_fn(std::span<const Value> args, Session&) {
  return algebra::nlerp(quaternion_arg(args, 0, "nlerp", "q0"), quaternion_arg(args, 1, "nlerp", "q1"),
                        scalar_arg(args, 2, "nlerp", "t"));
}

Value squad_fn(std::span<const Value> args, Session&) {
  return algebra::squad(quaternion_arg(args, 0, "squad", "q0"), quaternion_arg(args, 1, "squad", "q1"),
                        quaternion_arg(args, 2, "squad", "s0"), quaternion_arg(args, 3, "squad", "s1"),
                        scalar_arg(args, 4, "squad", "t"));
}

Value sclerp_fn(std::span<const Value> args, Session&) {
  return algebra::sclerp(dual_arg(args, 0, "sclerp", "q̌0"), dual_arg(args, 1, "sclerp", "q̌1"),
                         scalar_arg(args, 2, "sclerp", "t"));
}

Value pow_fn(std::span<const Value> args, Session&) { return power(args[0], args[1]); }

Value screw_fn(std::span<const Value> args, Session& s) {
  algebra::Screw sc = algebra::screw(to_dual_quaternion(args[0]));
  return Record{{{"axis", sc.axis},
                 {"angle", angle_value(sc.angle, s.settings.degrees)},
                 {"displacement", sc.displacement},
                 {"moment", sc.moment}}};
}

Value dh_fn(std::span<const Value> args, Session&) {
  return algebra::dh(scalar_arg(args, 0, "dh", "θ"), scalar_arg(args, 1, "dh", "d"), scalar_arg(args, 2, "dh", "a"),
                     scalar_arg(args, 3, "dh", "α"));
}

Value mdh_fn(std::span<const Value> args, Session&) {
  return algebra::mdh(scalar_arg(args, 0, "mdh", "α"), scalar_arg(args, 1, "mdh", "a"), scalar_arg(args, 2, "mdh", "θ"),
                      scalar_arg(args, 3, "mdh", "d"));
}

const Builtin k_builtins[] = {
    {"conj", 1, 1, "conj(x)", "conjugate; for a dual quaternion the document's combined conjugate",
     "q̄ = (a, −v); q̌̄ = (a, −v, −aε, vε)", "conj((1, 0, 0, (3, 1, 0)))", "(1, 0, 0, (3, 1, 0))", conj_fn},
    {"qconj", 1, 1, "qconj(x)", "quaternion conjugate of both parts of a dual quaternion",
     "(q, qε) ↦ (q̄, q̄ε)", "qconj((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (-2, -3, -4), 5, (-6, -7, -8))", qconj_fn},
    {"dconj", 1, 1, "dconj(x)", "dual conjugate: negates the dual part", "(q, qε) ↦ (q, −qε)",
     "dconj((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (2, 3, 4), -5, (-6, -7, -8))", dconj_fn},
    {"inv", 1, 1, "inv(x)", "inverse; of a dual quaternion too (its real part must not be 0)",
     "q⁻¹ = q̄ / ‖q‖²; (q + ε qε)⁻¹ = q⁻¹ − ε q⁻¹ qε q⁻¹", "inv(1 + i)", "(1/2, (-1/2, 0, 0))", inv_fn},
    {"norm", 1, 1, "norm(x)", "norm ‖x‖; of a dual quaternion the dual number ‖q‖ + ε⟨q, qε⟩/‖q‖",
     "‖q‖ = √(a² + ⟨v, v⟩)", "norm((1, (1, 1, 1)))", "2", norm_fn},
    {"norm2", 1, 1, "norm2(x)", "squared norm ‖x‖² (stays rational for rational input)",
     "‖q‖² = a² + ⟨v, v⟩", "norm2((1, (2, 3, 4)))", "30", norm2_fn},
    {"unit", 1, 1, "unit(x)", "x divided by its norm (a dual quaternion by its real part's norm)",
     "q / ‖q‖", "unit([3, 0, 4])", "(3/5, 0, 4/5)", unit_fn},
    {"dot", 2, 2, "dot(a, b)", "inner product of two vectors or two quaternions", "⟨v, u⟩",
     "dot([1, 2, 3], [4, 5, 6])", "32", dot_fn},
    {"cross", 2, 2, "cross(a, b)", "cross product of two vectors or pure quaternions (also written a × b)", "v × u",
     "cross([1, 0, 0], [0, 1, 0])", "(0, 0, 1)", cross_fn},
    {"rot", 2, 2, "rot(axis, θ)", "the unit quaternion rotating by θ about axis (normalised)",
     "q = (cos θ/2, sin θ/2 v̂)", "rot([0, 0, 1], π/2)", "(1/√2, (0, 0, 1/√2))", rot_fn},
    {"trans", 1, 1, "trans(T)", "the dual quaternion translating by T", "q̌_T = (1, 0, 0, T/2)",
     "trans([0, 2, 4])", "(1, 0, 0, (0, 1, 2))", trans_fn},
    {"point", 1, 1, "point(x)", "the point x as a dual quaternion", "x̌ = (1, 0, 0, x)", "point([3, 1, 0])",
     "(1, 0, 0, (3, 1, 0))", point_fn},
    {"R", 2, 2, "R(q, x)", "rotation of x (a vector or a quaternion) by q; returns x's kind",
     "R_q(x) = q x q⁻¹", "R(rot([0, 0, 1], π/2), [1, 0, 0])", "(0, 1, 0)", r_fn},
    {"F", 2, 2, "F(q̌, x)", "the dual-quaternion transform of a point x (vector or dual quaternion)",
     "F_q̌(x̌) = q̌ x̌ q̌̄", "F(trans([0, 2, 4]), [3, 1, 0])", "(1, 0, 0, (3, 3, 4))", f_fn},
    {"re", 1, 1, "re(q)", "the scalar part a of q = (a, v)", "re((a, v)) = a", "re((1, (2, 3, 4)))", "1", re_fn},
    {"vec", 1, 1, "vec(q)", "the vector part v of q = (a, v)", "vec((a, v)) = v", "vec((1, (2, 3, 4)))",
     "(2, 3, 4)", vec_fn},
    {"real", 1, 1, "real(q̌)", "the real (quaternion) part q of q̌ = q + ε qε", "real(q + ε qε) = q",
     "real((1, (2, 3, 4), 5, (6, 7, 8)))", "(1, (2, 3, 4))", real_fn},
    {"dual", 1, 1, "dual(q̌)", "the dual part qε of q̌ = q + ε qε", "dual(q + ε qε) = qε",
     "dual((1, (2, 3, 4), 5, (6, 7, 8)))", "(5, (6, 7, 8))", dual_fn},
    {"sqrt", 1, 1, "sqrt(x)", "square root of a scalar x ≥ 0 (also written √x)", "√x", "sqrt(8)", "2√2",
     QC_SCALAR(sqrt)},
    {"sin", 1, 1, "sin(x)", "sine; exact at rational multiples of π", "sin x", "sin(π/6)", "1/2", QC_SCALAR(sin)},
    {"cos", 1, 1, "cos(x)", "cosine; exact at rational multiples of π", "cos x", "cos(π/4)", "1/√2",
     QC_SCALAR(cos)},
    {"tan", 1, 1, "tan(x)", "tangent; exact at rational multiples of π", "tan x", "tan(π/3)", "√3",
     QC_SCALAR(tan)},
    {"asin", 1, 1, "asin(x)", "inverse sine, in [−π/2, π/2]", "asin x", "asin(1/2)", "π/6", QC_SCALAR(asin)},
    {"acos", 1, 1, "acos(x)", "inverse cosine, in [0, π]", "acos x", "acos(-1/2)", "2π/3", QC_SCALAR(acos)},
    {"atan", 1, 1, "atan(x)", "inverse tangent, in (−π/2, π/2)", "atan x", "atan(1)", "π/4", QC_SCALAR(atan)},
    {"atan2", 2, 2, "atan2(y, x)", "the angle of the point (x, y), in (−π, π]", "atan2(y, x)", "atan2(1, -1)",
     "3π/4", atan2_fn},
    {"approx", 1, 1, "approx(x)", "x with every component as a decimal approximation", "x ≈ …", "approx(1/3)",
     "≈0.333333333333333", approx_fn},
    {"matrix", 1, 1, "matrix(q)", "the 3×3 rotation matrix of q, or the 4×4 homogeneous matrix of a dual quaternion",
     "R x = q x q⁻¹", "matrix(rot([0, 0, 1], π/2))", "[[0, -1, 0],\n [1, 0, 0],\n [0, 0, 1]]", matrix_fn},
    {"frommatrix", 1, 1, "frommatrix(M)", "the unit quaternion of a 3×3 rotation matrix (dual quaternion of a 4×4)",
     "inverse of matrix", "frommatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])", "(1/√2, (0, 0, 1/√2))", frommatrix_fn},
    {"transpose", 1, 1, "transpose(M)", "the transposed matrix", "Mᵀ", "transpose([[1, 2], [3, 4]])",
     "[[1, 3],\n [2, 4]]", transpose_fn},
    {"det", 1, 1, "det(M)", "the determinant of a square matrix", "det M", "det([[1, 2], [3, 4]])", "-2", det_fn},
    {"axis", 1, 1, "axis(q)", "the unit rotation axis of q (the identity: (1, 0, 0))", "v̂ of q = (cos θ/2, sin θ/2 v̂)",
     "axis(rot([0, 0, 2], π/2))", "(0, 0, 1)", axis_fn},
    {"angle", 1, 1, "angle(q)", "the rotation angle of q, in [0, π]", "θ of q = (cos θ/2, sin θ/2 v̂)",
     "angle(rot([0, 0, 1], π/2))", "π/2", angle_fn},
    {"rotvec", 1, 1, "rotvec(q)", "the rotation vector θ v̂", "θ v̂", "rotvec(rot([0, 0, 1], π/2))", "(0, 0, π/2)",
     rotvec_fn},
    {"fromrotvec", 1, 1, "fromrotvec(v)", "the unit quaternion turning by ‖v‖ about v", "rot(v, ‖v‖)",
     "fromrotvec([0, 0, π/2])", "(1/√2, (0, 0, 1/√2))", fromrotvec_fn},
    {"euler", 2, 2, "euler(q, \"ZYX\")", "Euler angles of q for a sequence: upper case intrinsic, lower case extrinsic",
     "q = fromeuler(s, a, b, c)", "euler(fromeuler(\"ZYX\", π/2, π/6, π/3), \"ZYX\")", "(π/2, π/6, π/3)", euler_fn},
    {"fromeuler", 4, 4, "fromeuler(\"ZYX\", a, b, c)", "the quaternion of Euler angles a, b, c about a sequence of axes",
     "intrinsic ZYX: rot(z, a) rot(y, b) rot(x, c)", "fromeuler(\"ZYX\", π/2, 0, 0)", "(1/√2, (0, 0, 1/√2))",
     fromeuler_fn},
    {"exp", 1, 1, "exp(q)", "exponential; exact when the scalar part is 0; of a pure dual quaternion, a screw",
     "exp(a, v) = eᵃ (cos ‖v‖, sin ‖v‖ v̂)", "exp((0, [0, 0, π/2]))", "(0, (0, 0, 1))", exp_fn},
    {"log", 1, 1, "log(q)", "logarithm; exact when ‖q‖ = 1; of a unit dual quaternion, (θ/2 + ε d/2)(l̂ + ε m)",
     "log q = (ln ‖q‖, acos(a/‖q‖) v̂)", "log(k)", "(0, (0, 0, π/2))", log_fn},
    {"pow", 2, 2, "pow(x, t)", "x to the power t, the function form of x^t (any kind ^ takes)", "xᵗ",
     "pow(rot([0, 0, 1], π/2), 1/2)", "(√(2+√2)/2, (0, 0, √(2-√2)/2))", pow_fn},
    {"slerp", 3, 3, "slerp(q0, q1, t)", "spherical interpolation on the shorter arc", "q0 (q0⁻¹ q1)ᵗ",
     "slerp(1, rot([0, 0, 1], π/2), 1/2)", "(√(2+√2)/2, (0, 0, √(2-√2)/2))", slerp_fn},
    {"nlerp", 3, 3, "nlerp(q0, q1, t)", "normalised linear interpolation on the shorter arc",
     "unit((1 − t) q0 + t q1)", "nlerp(1, k, 1/2)", "(1/√2, (0, 0, 1/√2))", nlerp_fn},
    {"squad", 5, 5, "squad(q0, q1, s0, s1, t)", "spherical quadrangle interpolation (Shoemake)",
     "slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t))", "squad(1, k, 1, k, 1)", "(0, (0, 0, 1))",
     squad_fn},
    {"sclerp", 3, 3, "sclerp(q̌0, q̌1, t)", "screw linear interpolation of unit dual quaternions", "q̌0 (q̌0⁻¹ q̌1)ᵗ",
     "sclerp(trans([0, 0, 0]), trans([2, 4, 6]), 1/2)", "(1, 0, 0, (1/2, 1, 3/2))", sclerp_fn},
    {"screw", 1, 1, "screw(q̌)", "the screw of a dual quaternion: axis, angle, displacement along the axis, moment",
     "q̌ = cos(θ̂/2) + sin(θ̂/2)(l̂ + ε m), θ̂ = θ + ε d", "screw(rot([0, 0, 1], π/2) * trans([0, 0, 2]))",
     "(axis: (0, 0, 1), angle: π/2, displacement: 2, moment: (0, 0, 0))", screw_fn},
    {"dh", 4, 4, "dh(θ, d, a, α)", "one Denavit–Hartenberg link (standard convention)",
     "Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)", "dh(π/2, 0, 1, 0)", "(1/√2, (0, 0, 1/√2), 0, (1/(2√2), 1/(2√2), 0))",
     dh_fn},
    {"mdh", 4, 4, "mdh(α, a, θ, d)", "one Denavit–Hartenberg link, modified (Craig) convention: α, a of the link before",
     "Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)", "mdh(π/2, 1, 0, 0)", "(1/√2, (1/√2, 0, 0), -1/(2√2), (1/(2√2), 0, 0))",
     mdh_fn},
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

const BuiltinGroup k_groups[] = {
    {"Parts and conjugates", "re vec real dual conj qconj dconj"},
    {"Norms, inverse and products", "norm norm2 unit inv dot cross"},
    {"Rotations", "rot R axis angle rotvec fromrotvec euler fromeuler"},
    {"Rigid motions and robot links", "trans point F screw dh mdh"},
    {"Matrices", "matrix frommatrix transpose det"},
    {"Exponential and interpolation", "exp log pow slerp nlerp squad sclerp"},
    {"Scalar functions", "sqrt sin cos tan asin acos atan atan2 approx"},
};

constexpr std::string_view k_euler_sequences[] = {
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
};

}  // namespace

std::span<const Builtin> builtins() { return k_builtins; }
std::span<const BuiltinGroup> builtin_groups() { return k_groups; }
std::span<const std::string_view> euler_sequences() { return k_euler_sequences; }
std::span<const Constant> constants() { return k_constants; }

const Builtin* find_builtin(std::string_view name) {
  for (const auto& b : k_builtins)
    if (b.name == name) return &b;
  return nullptr;
}

const Constant* find_constant(std::string_view name) {
  for (const auto& c : k_constants)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace qc::lang
