// The rotation toolkit: each function is one textbook formula, written so that exact input stays
// exact (divide by ‖q‖² rather than normalise, recover angles by atan2 of exact entries so that
// Calcium can recognise rational multiples of π) and approximate input stays accurate (Shepperd's
// pivot, atan2 rather than asin/acos near the poles).
#include "algebra/rotation.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "algebra/op_counts.hpp"

namespace qc::algebra {

using number::NumberError;

namespace {

Number two(Context& ctx) { return Number::integer(ctx, 2); }

Vector3 unit_x(Context& ctx) {
  return make_vector(Number::integer(ctx, 1), Number::integer(ctx, 0), Number::integer(ctx, 0));
}

bool all_exact(const Matrix3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!m(i, j).is_exact()) return false;
  return true;
}

// x = y exactly for exact operands, within k_rotation_tolerance otherwise.
bool matches(const Number& x, const Number& y) {
  if (x.is_exact() && y.is_exact()) return x == y;
  return std::fabs(x.to_double() - y.to_double()) <= k_rotation_tolerance;
}

// p/q with q ≤ 360 when x/π is that fraction to 1e-12: a candidate for an exact angle pπ/q.
bool pi_fraction(double x, long& p, long& q) {
  double turns = x / std::numbers::pi;
  for (q = 1; q <= 360; ++q) {
    double r = std::round(turns * static_cast<double>(q));
    if (std::fabs(r / static_cast<double>(q) - turns) <= 1e-12) {
      p = static_cast<long>(r);
      return true;
    }
  }
  return false;
}

// An angle from atan2 moved into (−π, π]: a −0.0 in doubles can give −π.
Number principal(Number x) {
  Number pi = Number::pi(x.context());
  if (compare(x, -pi) <= 0) x += two(x.context()) * pi;
  return x;
}

// q / ‖q‖, skipped when q is already a unit quaternion.
Quaternion unit(const Quaternion& q) {
  Number n2 = q.norm2();
  if (n2.is_zero()) throw NumberError("the zero quaternion is not a rotation");
  return n2.is_one() ? q : q / sqrt(n2);
}

Number quaternion_dot(const Quaternion& p, const Quaternion& q) {
  return p.scalar() * q.scalar() + dot(p.vector(), q.vector());
}

// q̌ / ‖q̌‖ with ‖q̌‖ = ‖q‖ + ε ⟨q, qε⟩ / ‖q‖: (q/‖q‖, qε/‖q‖ − q ⟨q, qε⟩ / ‖q‖³).
DualQuaternion unit(const DualQuaternion& d) {
  Number n2 = d.real().norm2();
  if (n2.is_zero()) throw NumberError("a dual quaternion with zero real part is not a rigid motion");
  Number c = quaternion_dot(d.real(), d.dual());
  if (n2.is_one() && c.is_zero()) return d;
  Number n = sqrt(n2);
  return DualQuaternion(d.real() / n, d.dual() / n - d.real() * (c / (n2 * n)));
}

// The polar form of q ≠ 0: ‖q‖² , the angle φ = atan2(‖v‖, a) ∈ [0, π] and the unit axis v/‖v‖
// ((1, 0, 0) when v = 0).
struct Polar {
  Number norm2;
  Number phi;
  Vector3 axis;
};

Polar polar(const Quaternion& q) {
  Number n2 = q.norm2();
  if (n2.is_zero()) throw NumberError("the zero quaternion has no polar form");
  Number vn = norm(q.vector());
  if (vn.is_zero()) {
    Number phi = q.scalar().sign() > 0 ? q.scalar().zero() : Number::pi(q.context());
    return {n2, phi, unit_x(q.context())};
  }
  count(0, 0, 3, 0, 1);  // atan2(‖v‖, a) and v / ‖v‖
  return {n2, atan2(vn, q.scalar()), q.vector() / vn};
}

Quaternion power_by_products(const Quaternion& q, long n) {
  Quaternion base = n < 0 ? q.inverse() : q;
  unsigned long e = n < 0 ? 0UL - static_cast<unsigned long>(n) : static_cast<unsigned long>(n);  // |LONG_MIN| too
  return power_by_squaring(std::move(base), e, Quaternion::one(q.context()),
                           [](const Quaternion& a, const Quaternion& b) { return a * b; });
}

// ---- Euler sequences ----

struct Sequence {
  // axes of the equivalent intrinsic sequence, R = R_i(a) R_j(b) R_k(c)
  int i, j, k;
  bool extrinsic;
};

Sequence parse_sequence(std::string_view s) {
  auto bad = [&]() {
    return NumberError("not an Euler sequence: '" + std::string(s) +
                       "' (expected three of x, y, z, all upper case for intrinsic or all lower case for "
                       "extrinsic, with no axis twice in a row)");
  };
  if (s.size() != 3) throw bad();
  bool upper = s[0] >= 'X' && s[0] <= 'Z';
  std::array<int, 3> axes{};
  for (int n = 0; n < 3; ++n) {
    char c = s[static_cast<std::size_t>(n)];
    char base = upper ? 'X' : 'x';
    if (c < base || c > base + 2) throw bad();
    axes[static_cast<std::size_t>(n)] = c - base;
  }
  if (axes[0] == axes[1] || axes[1] == axes[2]) throw bad();
  // extrinsic "ijk" with (a, b, c) is intrinsic "KJI" with (c, b, a)
  if (!upper) return {axes[2], axes[1], axes[0], true};
  return {axes[0], axes[1], axes[2], false};
}

Vector3 basis(Context& ctx, int axis) {
  Vector3 v = zero_vector(ctx);
  v(axis) = Number::integer(ctx, 1);
  return v;
}

}  // namespace

// ---- matrices ----

// (A B)ᵢⱼ = Σₖ Aᵢₖ Bₖⱼ: 27 mul + 18 add
Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  count(27, 18);
  return a * b;
}

// (M x)ᵢ = Σⱼ Mᵢⱼ xⱼ: 9 mul + 6 add
Vector3 multiply(const Matrix3& a, const Vector3& x) {
  count(9, 6);
  return a * x;
}

// 64 mul + 48 add
Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  count(64, 48);
  return a * b;
}

// R x + t: 9 mul + 9 add
Vector3 apply(const Matrix4& m, const Vector3& x) {
  count(9, 9);
  Vector3 out;
  for (int i = 0; i < 3; ++i) out(i) = m(i, 0) * x(0) + m(i, 1) * x(1) + m(i, 2) * x(2) + m(i, 3);
  return out;
}

Matrix3 rotation_matrix(const Quaternion& q) {
  Number n2 = q.norm2();
  if (n2.is_zero()) throw NumberError("the zero quaternion is not a rotation");
  const auto [a, b, c, d] = q.components();
  Number aa = a * a, bb = b * b, cc = c * c, dd = d * d;
  Number ab = a * b, ac = a * c, ad = a * d, bc = b * c, bd = b * d, cd = c * d;
  // the ten products, the three diagonal sums of four terms, the six 2(… ± …)
  count(16, 15);
  Number t = two(q.context());
  Matrix3 m;
  m << aa + bb - cc - dd, t * (bc - ad), t * (bd + ac),  //
      t * (bc + ad), aa - bb + cc - dd, t * (cd - ab),   //
      t * (bd - ac), t * (cd + ab), aa - bb - cc + dd;
  if (!n2.is_one()) {
    count(0, 0, 9);
    m /= n2;
  }
  return m;
}

Matrix4 homogeneous_matrix(const DualQuaternion& d) {
  Number n2 = d.real().norm2();
  if (n2.is_zero()) throw NumberError("a dual quaternion with zero real part is not a rigid motion");
  Matrix3 r = rotation_matrix(d.real());
  Vector3 t = (d.dual() * d.real().conj()).vector() * two(d.context());
  count(3, 0);
  if (!n2.is_one()) {
    count(0, 0, 3);
    t /= n2;
  }
  Number zero = n2.zero(), one = n2.one();
  Matrix4 m;
  m << r(0, 0), r(0, 1), r(0, 2), t(0),  //
      r(1, 0), r(1, 1), r(1, 2), t(1),   //
      r(2, 0), r(2, 1), r(2, 2), t(2),   //
      zero, zero, zero, one;
  return m;
}

std::string short_decimal(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", x);
  return buf;
}

Quaternion from_rotation_matrix(const Matrix3& m_in) {
  Context& ctx = m_in(0, 0).context();
  Number zero = Number::integer(ctx, 0), one = Number::integer(ctx, 1);
  Matrix3 m = m_in;
  Matrix3 g = m.transpose() * m;
  Number det = m.determinant();
  // how far from a rotation: the largest entry of MᵀM − I, and |det M − 1|
  double off = 0.0;
  bool orthogonal = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Number e = g(i, j) - (i == j ? one : zero);
      off = std::max(off, std::fabs(e.to_double()));
      orthogonal = orthogonal && matches(g(i, j), i == j ? one : zero);
    }
  if (det.sign() < 0 && std::fabs(det.to_double() + 1.0) <= k_matrix_tolerance)
    throw NumberError("not a rotation matrix: determinant is -1 (a reflection)");
  bool unit_det = matches(det, one);
  double det_off = std::fabs((det - one).to_double());
  if (!orthogonal || !unit_det) {
    // Printed by another tool (6 decimals from MATLAB or ROS, 17 digits from numpy): the nearest
    // rotation, in balls; farther than k_matrix_tolerance it is no rotation at all.
    double worst = std::max(off, det_off);
    if (worst > k_matrix_tolerance) {
      throw NumberError(std::string("not a rotation matrix: ") + (orthogonal ? "its determinant is " : "MᵀM is ") +
                        short_decimal(worst) + " away from " + (orthogonal ? "1" : "the identity") + " (up to " +
                        short_decimal(k_matrix_tolerance) + " is taken as rounding)");
    }
    if (worst > k_rotation_tolerance)
      ctx.events.warn("the matrix is " + short_decimal(worst) +
                      " away from a rotation; it is read as the rotation it approximates");
    m = m.unaryExpr([](const Number& x) { return x.to_approximate(); });
  }

  // Shepperd: 4w² = 1 + tr, 4x² = 1 + 2M00 − tr, …; divide by the largest of the four.
  Number tr = m(0, 0) + m(1, 1) + m(2, 2);
  int pivot = -1;  // −1: the trace, else the diagonal index
  Number best = tr;
  for (int i = 0; i < 3; ++i)
    if (compare(m(i, i), best) > 0) {
      best = m(i, i);
      pivot = i;
    }
  Number four = Number::integer(ctx, 4);
  std::array<Number, 4> c;  // w, x, y, z
  if (pivot < 0) {
    Number s = sqrt(one + tr) * two(ctx);  // 4w
    c = {s / four, (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s, (m(1, 0) - m(0, 1)) / s};
  } else {
    int i = pivot, j = (i + 1) % 3, k = (i + 2) % 3;
    Number s = sqrt(one + two(ctx) * m(i, i) - tr) * two(ctx);  // 4 times component i
    c[static_cast<std::size_t>(1 + i)] = s / four;
    c[0] = (m(k, j) - m(j, k)) / s;
    c[static_cast<std::size_t>(1 + j)] = (m(j, i) + m(i, j)) / s;
    c[static_cast<std::size_t>(1 + k)] = (m(k, i) + m(i, k)) / s;
  }
  // the sign: scalar part ≥ 0, and at 180° the first nonzero vector component > 0
  int sign = 0;
  for (const Number& x : c)
    if ((sign = x.sign()) != 0) break;
  Quaternion q = Quaternion::from_components(c[0], c[1], c[2], c[3]);
  if (!orthogonal || !unit_det) q = unit(q);  // Shepperd's q of a nearly orthogonal M, made unit
  return sign < 0 ? -q : q;
}

DualQuaternion from_homogeneous_matrix(const Matrix4& m) {
  Context& ctx = m(0, 0).context();
  Number zero = Number::integer(ctx, 0), one = Number::integer(ctx, 1);
  for (int j = 0; j < 4; ++j)
    if (!matches(m(3, j), j == 3 ? one : zero))
      throw NumberError("not a homogeneous transform: the last row is not (0, 0, 0, 1)");
  Matrix3 r = m.block<3, 3>(0, 0);
  Quaternion q = from_rotation_matrix(r);
  Vector3 half_t = m.block<3, 1>(0, 3) / two(ctx);
  return DualQuaternion(q, Quaternion::pure(half_t) * q);
}

// ---- axis, angle, rotation vector ----

Number angle(const Quaternion& q) {
  if (q.is_zero()) throw NumberError("the zero quaternion is not a rotation");
  count(1, 0, 0, 0, 1);  // 2 atan2(‖v‖, |a|)
  return two(q.context()) * atan2(norm(q.vector()), abs(q.scalar()));
}

Vector3 axis(const Quaternion& q) {
  if (q.is_zero()) throw NumberError("the zero quaternion is not a rotation");
  Number vn = norm(q.vector());
  if (vn.is_zero()) return unit_x(q.context());
  Vector3 v = q.vector() / vn;
  return q.scalar().sign() < 0 ? Vector3(-v) : v;
}

Vector3 rotvec(const Quaternion& q) { return axis(q) * angle(q); }

Quaternion from_rotvec(const Vector3& v) {
  if (is_zero(v)) return Quaternion::one(v(0).context());
  return axis_angle(v, norm(v));
}

// ---- Euler angles ----

Quaternion from_euler(std::string_view sequence, const Number& a, const Number& b, const Number& c) {
  Sequence s = parse_sequence(sequence);
  Context& ctx = a.context();
  const Number& first = s.extrinsic ? c : a;
  const Number& third = s.extrinsic ? a : c;
  return axis_angle(basis(ctx, s.i), first) * axis_angle(basis(ctx, s.j), b) * axis_angle(basis(ctx, s.k), third);
}

namespace {

// The angles from the entries of R, by atan2 / asin / acos of Numbers (exact when Calcium
// recognises the results as multiples of π), or in doubles when R is approximate.
EulerAngles angles_from_matrix(const Matrix3& r, const Sequence& s) {
  Context& ctx = r(0, 0).context();
  const int i = s.i, j = s.j;
  const bool proper = s.i == s.k;
  const int m = 3 - i - j;  // the axis not in {i, j}
  // +1 when (i, j, m) is a cyclic order of (x, y, z)
  const bool cyclic = (j - i + 3) % 3 == 1;
  auto signed_entry = [&](int row, int col) { return cyclic ? r(row, col) : Number(-r(row, col)); };
  const bool exact = all_exact(r);
  Number pi = Number::pi(ctx);

  EulerAngles out;
  bool lock;
  if (!proper) {
    // R = R_i(a) R_j(b) R_k(c): ε R_ik = sin b, R_ii = cos b cos c, ε R_ij = −cos b sin c,
    // ε R_jk = −sin a cos b, R_kk = cos a cos b (ε = +1 for a cyclic i, j, k)
    const int k = s.k;
    Number sb = signed_entry(i, k);
    if (exact) {
      lock = compare(abs(sb), sb.one()) == 0;
      out.second = lock ? pi * Number::rational(ctx, sb.sign(), 2) : asin(sb);
    } else {
      // cos b from its ball: locked only where the ball contains 0, the rule of every decision on
      // balls, so that --digits 30 tells a pitch of π/2 − 10⁻¹⁰ from π/2
      Number cb = sqrt(r(i, i) * r(i, i) + r(i, j) * r(i, j));
      lock = cb.is_zero();
      out.second = atan2(sb, cb);
    }
    if (!lock) {
      out.first = principal(atan2(-signed_entry(j, k), r(k, k)));
      out.third = principal(atan2(-signed_entry(i, j), r(i, i)));
    }
  } else {
    // R = R_i(a) R_j(b) R_i(c): R_ii = cos b, R_ij = sin b sin c, ε R_im = sin b cos c,
    // R_ji = sin a sin b, −ε R_mi = cos a sin b
    Number cb = r(i, i);
    if (exact) {
      lock = compare(abs(cb), cb.one()) == 0;
      out.second = lock ? (cb.sign() > 0 ? cb.zero() : pi) : acos(cb);
    } else {
      Number sb = sqrt(r(i, j) * r(i, j) + r(i, m) * r(i, m));
      lock = sb.is_zero();
      out.second = atan2(sb, cb);
    }
    if (!lock) {
      out.first = principal(atan2(r(j, i), -signed_entry(m, i)));
      out.third = principal(atan2(r(i, j), signed_entry(i, m)));
    }
  }
  if (lock) {
    // The returned third angle is 0, as SciPy sets it for intrinsic and extrinsic sequences alike.
    Number zero = exact ? Number::integer(ctx, 0) : Number::approximate(ctx, 0.0);
    if (!s.extrinsic) {
      // third = 0: column j of R_i(a) R_j(b) is R_i(a) e_j, so R_jj = cos a, ε R_mj = sin a
      out.first = principal(atan2(signed_entry(m, j), r(j, j)));
      out.third = zero;
    } else {
      // extrinsic: the intrinsic first angle is the returned third. first = 0: row j of
      // R_j(b) R_k(c) is row j of R_k(c), so R_jj = cos c and sin c = ε R_ji (k = m, Tait–Bryan)
      // or −ε R_jm (k = i, proper Euler)
      out.first = zero;
      out.third = principal(atan2(proper ? Number(-signed_entry(j, m)) : signed_entry(j, i), r(j, j)));
    }
  }
  out.gimbal_lock = lock;
  if (s.extrinsic) std::swap(out.first, out.third);
  return out;
}

EulerAngles exact_or_approximate_euler(const Quaternion& q, std::string_view sequence) {
  Sequence s = parse_sequence(sequence);
  Matrix3 r = rotation_matrix(q);
  if (!all_exact(r)) return angles_from_matrix(r, s);
  // Exact q: Calcium often cannot recognise atan2 of entries built from several radicals (the
  // algebraic number it would need has too high a degree), and trying is slow. So the angles in
  // doubles propose pπ/q values, accepted when from_euler of them is ±q exactly.
  Matrix3 rd = r.unaryExpr([](const Number& x) { return x.to_approximate(); });
  EulerAngles guess = angles_from_matrix(rd, s);
  Context& ctx = q.context();
  std::array<Number, 3> exact;
  std::array<long, 3> p{}, den{};
  const Number* parts[] = {&guess.first, &guess.second, &guess.third};
  bool all = true;
  for (std::size_t n = 0; n < 3 && all; ++n) {
    all = pi_fraction(parts[n]->to_double(), p[n], den[n]);
    if (all) exact[n] = Number::pi(ctx) * Number::rational(ctx, p[n], den[n]);
  }
  if (all) {
    Quaternion u = unit(q);
    Quaternion candidate = from_euler(sequence, exact[0], exact[1], exact[2]);
    if (candidate == u || candidate == -u) {
      // locked when the second angle is exactly ±π/2 (Tait–Bryan) or 0, π (proper Euler)
      bool lock = s.i == s.k ? (p[1] == 0 || p[1] == den[1]) : 2 * std::labs(p[1]) == den[1];
      return {exact[0], exact[1], exact[2], lock};
    }
  }
  return angles_from_matrix(r, s);
}

}  // namespace

EulerAngles euler(const Quaternion& q, std::string_view sequence) {
  EulerAngles e = exact_or_approximate_euler(q, sequence);
  if (e.gimbal_lock)
    q.context().events.warn(
        "gimbal lock: the first and third axes line up, so only the sum or the difference of their angles is "
        "determined; the third angle is set to 0");
  return e;
}

// ---- exponential, logarithm, power ----

Quaternion exp(const Quaternion& q) {
  Number scale = number::exp(q.scalar());
  Number vn = norm(q.vector());
  count(0, 0, 0, 0, 1);  // eᵃ
  if (vn.is_zero()) return Quaternion::real(scale);
  count(5, 0, 1, 0, 2);  // eᵃ cos ‖v‖, eᵃ sin ‖v‖ / ‖v‖ and its product with v
  return Quaternion(scale * cos(vn), q.vector() * (scale * sin(vn) / vn));
}

Quaternion log(const Quaternion& q) {
  Polar p = polar(q);
  count(3, 0, 1, 0, 1);  // ln ‖q‖² / 2 and φ v̂
  Number ln = number::log(p.norm2) / two(q.context());
  return Quaternion(ln, p.axis * p.phi);
}

Quaternion pow(const Quaternion& q, const Number& t) {
  long n;
  if (t.to_long(n) && n >= -64 && n <= 64) {
    if (q.is_zero()) {
      if (n < 0) throw NumberError("division by zero (the zero quaternion to a negative power)");
      return n == 0 ? Quaternion::one(q.context()) : q;
    }
    return power_by_products(q, n);
  }
  Polar p = polar(q);
  Number scale = p.norm2.is_one() ? p.norm2 : pow(p.norm2, t / two(q.context()));
  Number tphi = t * p.phi;
  count(6, 0, 1, 0, 3);  // ‖q‖ᵗ, t φ, cos and sin of it, and the four products
  return Quaternion(scale * cos(tphi), p.axis * (scale * sin(tphi)));
}

// ---- rotation between two directions, product matrices ----

Vector3 half_turn_axis(const Vector3& u) {
  int smallest = 0;
  for (int i = 1; i < 3; ++i)
    if (compare(abs(u(i)), abs(u(smallest))) < 0) smallest = i;
  Vector3 e = zero_vector(u(0).context());
  e(smallest) = Number::integer(u(0).context(), 1);
  Vector3 w = cross(u, e);
  return w / norm(w);
}

Quaternion from_vectors(const Vector3& u, const Vector3& v) {
  if (is_zero(u) || is_zero(v)) throw NumberError("fromvectors: the zero vector has no direction");
  Number nu = norm(u), nv = norm(v);
  Number d = dot(u, v);
  Vector3 c = cross(u, v);
  count(2, 1);  // ‖u‖‖v‖ + ⟨u, v⟩ beside the counted norms, dot and cross
  Number a = nu * nv + d;
  if (is_zero(c) && a.sign() <= 0) return Quaternion::pure(half_turn_axis(u));  // v against u
  return Quaternion(a, c).normalized();
}

namespace {

// rows of ±components: sign[r][c] times component index[r][c] of q
Matrix4 product_matrix(const Quaternion& q, const int (&index)[4][4], const int (&sign)[4][4]) {
  auto c = q.components();
  Matrix4 m;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      const Number& x = c[static_cast<std::size_t>(index[r][k])];
      m(r, k) = sign[r][k] < 0 ? -x : x;
    }
  return m;
}

}  // namespace

// p q for p = (a, b, c, d): L(p) = [a −b −c −d; b a −d c; c d a −b; d −c b a]
Matrix4 left_matrix(const Quaternion& p) {
  static constexpr int index[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  static constexpr int sign[4][4] = {{1, -1, -1, -1}, {1, 1, -1, 1}, {1, 1, 1, -1}, {1, -1, 1, 1}};
  return product_matrix(p, index, sign);
}

// p q for q = (a, b, c, d): R(q) = [a −b −c −d; b a d −c; c −d a b; d c −b a]
Matrix4 right_matrix(const Quaternion& q) {
  static constexpr int index[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  static constexpr int sign[4][4] = {{1, -1, -1, -1}, {1, 1, 1, -1}, {1, -1, 1, 1}, {1, 1, -1, 1}};
  return product_matrix(q, index, sign);
}

Quaternion pow(const Quaternion& q, const Quaternion& p) {
  if (is_zero(p.vector())) return pow(q, p.scalar());
  if (q.is_zero()) {
    if (p.scalar().sign() > 0) return q;
    throw NumberError("0 to a quaternion power is defined only when the power's scalar part is positive");
  }
  if (is_zero(q.vector()) && q.scalar().is_one()) return q;  // log 1 = 0
  return exp(log(q) * p);
}

// ---- interpolation ----

Quaternion slerp(const Quaternion& q0, const Quaternion& q1, const Number& t) {
  Quaternion a = unit(q0), b = unit(q1);
  if (quaternion_dot(a, b).sign() < 0) b = -b;
  Quaternion rel = a.conj() * b;
  if (!rel.is_exact() &&
      2.0 * std::atan2(norm(rel.vector()).to_double(), rel.scalar().to_double()) < k_rotation_tolerance)
    return nlerp(a, b, t);
  return a * pow(rel, t);
}

Quaternion nlerp(const Quaternion& q0, const Quaternion& q1, const Number& t) {
  Quaternion a = unit(q0), b = unit(q1);
  if (quaternion_dot(a, b).sign() < 0) b = -b;
  Quaternion mix = (t.one() - t) * a + t * b;
  if (mix.is_zero()) throw NumberError("nlerp passes through the zero quaternion");
  return mix.normalized();
}

Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1,
                 const Number& t) {
  Number h = two(t.context()) * t * (t.one() - t);
  return slerp(slerp(q0, q1, t), slerp(s0, s1, t), h);
}

// ---- dual quaternions ----

Screw screw(const DualQuaternion& d) {
  DualQuaternion u = unit(d);
  if (u.real().scalar().sign() < 0) u = -u;
  Context& ctx = d.context();
  const Quaternion& q = u.real();
  Vector3 t = (u.dual() * q.conj()).vector() * two(ctx);
  Number vn = norm(q.vector());
  if (vn.is_zero()) {
    // a pure translation: the screw's line is any line along t, the one through the origin
    Number tn = norm(t);
    Vector3 dir = tn.is_zero() ? unit_x(ctx) : Vector3(t / tn);
    return {dir, q.scalar().zero(), tn, zero_vector(ctx)};
  }
  Vector3 l = q.vector() / vn;  // sin θ/2 = vn, cos θ/2 = a
  Number theta = two(ctx) * atan2(vn, q.scalar());
  Number disp = dot(t, l);
  // vec(qε) = d/2 cos θ/2 l̂ + sin θ/2 m
  Vector3 mom = (u.dual().vector() - l * (disp / two(ctx) * q.scalar())) / vn;
  return {l, theta, disp, mom};
}

DualQuaternion from_screw(const Screw& s) {
  Context& ctx = s.angle.context();
  Number half = s.angle / two(ctx), hd = s.displacement / two(ctx);
  Number c = cos(half), sn = sin(half);
  Vector3 l = s.axis / norm(s.axis);
  return DualQuaternion(Quaternion(c, l * sn), Quaternion(-hd * sn, l * (hd * c) + s.moment * sn));
}

DualQuaternion log(const DualQuaternion& d) {
  Screw s = screw(d);
  Context& ctx = d.context();
  Number half_angle = s.angle / two(ctx), half_disp = s.displacement / two(ctx);
  return DualQuaternion(Quaternion::pure(s.axis * half_angle),
                        Quaternion::pure(s.moment * half_angle + s.axis * half_disp));
}

DualQuaternion exp(const DualQuaternion& xi) {
  if (!xi.real().scalar().is_zero() || !xi.dual().scalar().is_zero())
    throw NumberError("exp takes a pure dual quaternion (0, w, 0, u), the logarithm of a screw");
  Context& ctx = xi.context();
  const Vector3& w = xi.real().vector();
  const Vector3& u = xi.dual().vector();
  Number half_angle = norm(w);
  if (half_angle.is_zero()) return DualQuaternion(Quaternion::one(ctx), Quaternion::pure(u));
  Vector3 l = w / half_angle;
  Number half_disp = dot(u, l);
  Vector3 moment = (u - l * half_disp) / half_angle;
  return from_screw(Screw{l, half_angle * two(ctx), half_disp * two(ctx), moment});
}

DualQuaternion pow(const DualQuaternion& d, const Number& t) {
  long n;
  if (t.to_long(n) && n >= -64 && n <= 64) {
    if (d.real().is_zero()) throw NumberError("a dual quaternion with zero real part has no power");
    DualQuaternion base = n < 0 ? d.inverse() : d;
    unsigned long e = static_cast<unsigned long>(n < 0 ? -n : n);
    return power_by_squaring(std::move(base), e, DualQuaternion::rotation(Quaternion::one(d.context())),
                             [](const DualQuaternion& a, const DualQuaternion& b) { return a * b; });
  }
  Screw s = screw(d);
  s.angle *= t;
  s.displacement *= t;
  return from_screw(s);
}

DualQuaternion sclerp(const DualQuaternion& d0, const DualQuaternion& d1, const Number& t) {
  DualQuaternion a = unit(d0), b = unit(d1);
  if (quaternion_dot(a.real(), b.real()).sign() < 0) b = -b;
  return a * pow(a.conj_quaternion() * b, t);
}

DualQuaternion dh(const Number& theta, const Number& d, const Number& a, const Number& alpha) {
  Context& ctx = theta.context();
  Number zero = Number::integer(ctx, 0);
  return DualQuaternion::rotation(axis_angle(basis(ctx, 2), theta)) *
         DualQuaternion::translation(make_vector(zero, zero, d)) *
         DualQuaternion::translation(make_vector(a, zero, zero)) *
         DualQuaternion::rotation(axis_angle(basis(ctx, 0), alpha));
}

DualQuaternion mdh(const Number& alpha, const Number& a, const Number& theta, const Number& d) {
  Context& ctx = theta.context();
  Number zero = Number::integer(ctx, 0);
  return DualQuaternion::rotation(axis_angle(basis(ctx, 0), alpha)) *
         DualQuaternion::translation(make_vector(a, zero, zero)) *
         DualQuaternion::rotation(axis_angle(basis(ctx, 2), theta)) *
         DualQuaternion::translation(make_vector(zero, zero, d));
}

// ---- the formulas of the advantages slide, for compare() ----

Vector3 rotate_unit(const Quaternion& q, const Vector3& x) {
  // t = 2 (v × x); x' = x + a t + v × t: 18 mul + 12 add
  const Vector3& v = q.vector();
  Vector3 c = cross(v, x);
  count(3, 0);
  Vector3 t = c * two(q.context());
  Vector3 w = cross(v, t);
  count(3, 6);
  return Vector3(x + t * q.scalar() + w);
}

Matrix3 inverse(const Matrix3& m) {
  // the adjugate: nine 2×2 cofactors (2 mul + 1 add each), det M along the first row from three of
  // them (3 mul + 2 add), and nine divisions
  count(21, 11, 9);
  Matrix3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      c(i, j) = m(r0, c0) * m(r1, c1) - m(r0, c1) * m(r1, c0);
    }
  Number det = m(0, 0) * c(0, 0) + m(0, 1) * c(0, 1) + m(0, 2) * c(0, 2);
  if (det.is_zero()) throw NumberError("the matrix is singular: it has no inverse");
  Matrix3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = c(j, i) / det;
  return out;
}

Matrix3 gram_schmidt(const Matrix3& m) {
  // e₀ = c₀/‖c₀‖; e₁ = unit(c₁ − ⟨c₁, e₀⟩ e₀); e₂ = unit(c₂ − ⟨c₂, e₀⟩ e₀ − ⟨c₂, e₁⟩ e₁)
  auto normalised = [](const Vector3& c) {
    Number n2 = dot(c, c);
    count(0, 0, 3, 1);
    Number n = sqrt(n2);
    if (n.is_zero()) throw NumberError("the columns are linearly dependent");
    return Vector3(c / n);
  };
  auto minus_projection = [](const Vector3& c, const Vector3& e) {
    Number p = dot(c, e);
    count(3, 3);
    return Vector3(c - e * p);
  };
  Vector3 e0 = normalised(m.col(0));
  Vector3 e1 = normalised(minus_projection(m.col(1), e0));
  Vector3 e2 = normalised(minus_projection(minus_projection(m.col(2), e0), e1));
  Matrix3 out;
  out.col(0) = e0;
  out.col(1) = e1;
  out.col(2) = e2;
  return out;
}

}  // namespace qc::algebra
