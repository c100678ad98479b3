// Tests of the rotation toolkit against values derived by hand (the matrices of 90° turns, the
// Denavit–Hartenberg matrix, a planar arm's end point, screws of rotations about shifted lines) and
// against independent computations (R x against rotate(q, x), Euler matrices as products of the
// elementary matrices written out here, round trips over seeded random rotations with rational
// axes and angles kπ/6 or kπ/12). Exact values are compared exactly; approximate ones within a
// stated bound.
#include <catch2/catch.hpp>

#include <Eigen/LU>  // MatrixBase::determinant is defined here

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "algebra/rotation.hpp"

namespace {

using qc::algebra::DualQuaternion;
using qc::algebra::Matrix3;
using qc::algebra::Matrix4;
using qc::algebra::Quaternion;
using qc::algebra::Vector3;
using qc::number::Context;
using qc::number::Number;
using qc::number::NumberError;
namespace algebra = qc::algebra;

class Random {
 public:
  Random(Context& ctx, std::uint32_t seed) : ctx_(ctx), gen_(seed) {}
  long integer(long lo, long hi) { return lo + static_cast<long>(gen_() % static_cast<std::uint32_t>(hi - lo + 1)); }
  Number rational() { return Number::rational(ctx_, integer(-9, 9), integer(1, 5)); }
  Vector3 vector() { return algebra::make_vector(rational(), rational(), rational()); }
  Vector3 nonzero_vector() {
    for (;;) {
      Vector3 v = vector();
      if (!algebra::is_zero(v)) return v;
    }
  }
  Quaternion nonzero_quaternion() {
    for (;;) {
      Quaternion q(rational(), vector());
      if (!q.is_zero()) return q;
    }
  }
  // kπ/6, k in 0..11
  Number angle() { return Number::pi(ctx_) * Number::rational(ctx_, integer(0, 11), 6); }
  Quaternion rotation() { return algebra::axis_angle(nonzero_vector(), angle()); }

 private:
  Context& ctx_;
  std::mt19937 gen_;
};

struct Rot {
  Context ctx;
  Number n(long value) { return Number::integer(ctx, value); }
  Number q(long num, long den) { return Number::rational(ctx, num, den); }
  Number pi() { return Number::pi(ctx); }
  // p·π/q
  Number pi_times(long p, long den) { return Number::pi(ctx) * Number::rational(ctx, p, den); }
  Number approx(double x) { return Number::approximate(ctx, x); }
  Vector3 vec(long x, long y, long z) { return algebra::make_vector(n(x), n(y), n(z)); }
  Vector3 vec(Number x, Number y, Number z) { return algebra::make_vector(std::move(x), std::move(y), std::move(z)); }
  Quaternion quat(long w, long x, long y, long z) { return Quaternion::from_components(n(w), n(x), n(y), n(z)); }
  Quaternion about_z(const Number& theta) { return algebra::axis_angle(vec(0, 0, 1), theta); }
  Quaternion about_x(const Number& theta) { return algebra::axis_angle(vec(1, 0, 0), theta); }
  DualQuaternion dual_one() { return DualQuaternion(Quaternion::one(ctx), Quaternion::real(n(0))); }
  Matrix3 mat3(std::initializer_list<long> e) {
    Matrix3 m;
    auto it = e.begin();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = n(*it++);
    return m;
  }
  // the elementary rotation matrices, written out
  Matrix3 rx(const Number& t) {
    Matrix3 m;
    m << n(1), n(0), n(0), n(0), cos(t), -sin(t), n(0), sin(t), cos(t);
    return m;
  }
  Matrix3 ry(const Number& t) {
    Matrix3 m;
    m << cos(t), n(0), sin(t), n(0), n(1), n(0), -sin(t), n(0), cos(t);
    return m;
  }
  Matrix3 rz(const Number& t) {
    Matrix3 m;
    m << cos(t), -sin(t), n(0), sin(t), cos(t), n(0), n(0), n(0), n(1);
    return m;
  }
  Matrix3 elementary(char axis, const Number& t) {
    switch (axis) {
      case 'x': case 'X': return rx(t);
      case 'y': case 'Y': return ry(t);
      default: return rz(t);
    }
  }
};

Matrix3 mul3(const Matrix3& a, const Matrix3& b, const Matrix3& c) {
  return Matrix3(a * b * c);
}

bool equal(const Matrix3& a, const Matrix3& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(a(i, j) == b(i, j))) return false;
  return true;
}

bool equal(const Matrix4& a, const Matrix4& b) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!(a(i, j) == b(i, j))) return false;
  return true;
}

bool close(const Number& x, double y, double tol = 1e-12) { return std::fabs(x.to_double() - y) <= tol; }
bool close(const Number& x, const Number& y, double tol = 1e-12) { return close(x, y.to_double(), tol); }

bool close(const Quaternion& p, const Quaternion& q, double tol = 1e-12) {
  auto a = p.components(), b = q.components();
  for (int i = 0; i < 4; ++i)
    if (!close(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], tol)) return false;
  return true;
}

bool close(const DualQuaternion& p, const DualQuaternion& q, double tol = 1e-12) {
  return close(p.real(), q.real(), tol) && close(p.dual(), q.dual(), tol);
}

// the same rotation: q or −q
bool same_rotation(const Quaternion& p, const Quaternion& q) { return p == q || p == -q; }

}  // namespace

// ---- matrices ----

TEST_CASE_METHOD(Rot, "rotation matrices of 90° turns, written by hand", "[rotation][matrix]") {
  Matrix3 z = algebra::rotation_matrix(about_z(pi() / n(2)));
  CHECK(equal(z, mat3({0, -1, 0, 1, 0, 0, 0, 0, 1})));
  CHECK(z(0, 0).is_exact());
  CHECK(equal(algebra::rotation_matrix(about_x(pi() / n(2))), mat3({1, 0, 0, 0, 0, -1, 0, 1, 0})));
  CHECK(equal(algebra::rotation_matrix(algebra::axis_angle(vec(0, 1, 0), pi() / n(2))),
              mat3({0, 0, 1, 0, 1, 0, -1, 0, 0})));
  // a non-unit q is the rotation of q/‖q‖: 1 + i is 90° about x, 2k is 180° about z
  CHECK(equal(algebra::rotation_matrix(quat(1, 1, 0, 0)), mat3({1, 0, 0, 0, 0, -1, 0, 1, 0})));
  CHECK(equal(algebra::rotation_matrix(quat(0, 0, 0, 2)), mat3({-1, 0, 0, 0, -1, 0, 0, 0, 1})));
  CHECK(equal(algebra::rotation_matrix(Quaternion::one(ctx)), mat3({1, 0, 0, 0, 1, 0, 0, 0, 1})));
  // 120° about (1, 1, 1) permutes the axes x → y → z
  CHECK(equal(algebra::rotation_matrix(quat(1, 1, 1, 1)), mat3({0, 0, 1, 1, 0, 0, 0, 1, 0})));
  CHECK_THROWS_AS(algebra::rotation_matrix(quat(0, 0, 0, 0)), NumberError);
}

TEST_CASE_METHOD(Rot, "R x equals rotate(q, x), Rᵀ R = I and det R = 1 for random exact q", "[rotation][matrix]") {
  Random rnd(ctx, 11);
  Matrix3 id = mat3({1, 0, 0, 0, 1, 0, 0, 0, 1});
  for (int i = 0; i < 12; ++i) {
    Quaternion qq = rnd.nonzero_quaternion();
    Vector3 x = rnd.vector();
    Matrix3 r = algebra::rotation_matrix(qq);
    Vector3 rx = r * x;
    CHECK(algebra::equal(rx, algebra::rotate(qq, x)));
    CHECK(equal(Matrix3(r.transpose() * r), id));
    CHECK(r.determinant() == n(1));
  }
}

TEST_CASE_METHOD(Rot, "the homogeneous matrix of a rigid motion", "[rotation][matrix][dual]") {
  // translate by (1, 2, 3) after turning 90° about z
  DualQuaternion d = DualQuaternion::translation(vec(1, 2, 3)) * DualQuaternion::rotation(about_z(pi() / n(2)));
  Matrix4 want;
  want << n(0), n(-1), n(0), n(1), n(1), n(0), n(0), n(2), n(0), n(0), n(1), n(3), n(0), n(0), n(0), n(1);
  CHECK(equal(algebra::homogeneous_matrix(d), want));
  // a non-unit multiple is the same motion
  CHECK(equal(algebra::homogeneous_matrix(n(3) * d), want));
  // M [x; 1] = transform(d, x̌) for random exact motions
  Random rnd(ctx, 12);
  for (int i = 0; i < 6; ++i) {
    DualQuaternion m = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
    Vector3 x = rnd.vector();
    Vector3 moved = algebra::transform(m, DualQuaternion::point(x)).dual().vector();
    CHECK(algebra::equal(algebra::apply(algebra::homogeneous_matrix(m), x), moved));
  }
  CHECK_THROWS_AS(algebra::homogeneous_matrix(DualQuaternion(quat(0, 0, 0, 0), quat(1, 0, 0, 0))), NumberError);
}

TEST_CASE_METHOD(Rot, "from_rotation_matrix: hand-written matrices and the sign convention", "[rotation][matrix]") {
  Number h = sqrt(n(2)) / n(2);
  CHECK(algebra::from_rotation_matrix(mat3({0, -1, 0, 1, 0, 0, 0, 0, 1})) == Quaternion(h, vec(n(0), n(0), h)));
  CHECK(algebra::from_rotation_matrix(mat3({1, 0, 0, 0, 1, 0, 0, 0, 1})) == quat(1, 0, 0, 0));
  // 180° turns: the scalar part is 0 and the first nonzero vector component is positive
  CHECK(algebra::from_rotation_matrix(mat3({-1, 0, 0, 0, -1, 0, 0, 0, 1})) == quat(0, 0, 0, 1));
  CHECK(algebra::from_rotation_matrix(mat3({1, 0, 0, 0, -1, 0, 0, 0, -1})) == quat(0, 1, 0, 0));
  // 180° about (1, 2, 2)/3: R = 2 n nᵀ − I = [[−7, 4, 4], [4, −1, 8], [4, 8, −1]] / 9
  Matrix3 half = mat3({-7, 4, 4, 4, -1, 8, 4, 8, -1}) / n(9);
  CHECK(algebra::from_rotation_matrix(half) == Quaternion(n(0), vec(q(1, 3), q(2, 3), q(2, 3))));
  // 120° about (1, 1, 1): the matrix permuting the axes
  CHECK(algebra::from_rotation_matrix(mat3({0, 0, 1, 1, 0, 0, 0, 1, 0})) == quat(1, 1, 1, 1) / n(2));
  // the scalar part is made nonnegative: 270° about z comes back as −90°... as the same rotation
  Quaternion q270 = about_z(pi_times(3, 2));
  Quaternion back = algebra::from_rotation_matrix(algebra::rotation_matrix(q270));
  CHECK(back == -q270);
  CHECK(back.scalar().sign() > 0);
}

TEST_CASE_METHOD(Rot, "matrix ↔ quaternion round trips, exact, at random angles and at 180°", "[rotation][matrix]") {
  Random rnd(ctx, 13);
  for (int i = 0; i < 12; ++i) {
    Quaternion r = rnd.rotation();
    Quaternion back = algebra::from_rotation_matrix(algebra::rotation_matrix(r));
    CHECK(same_rotation(back, r));
    CHECK(back.scalar().sign() >= 0);
    CHECK(back.is_exact());
  }
  for (int i = 0; i < 6; ++i) {
    Quaternion r = algebra::axis_angle(rnd.nonzero_vector(), pi());
    CHECK(same_rotation(algebra::from_rotation_matrix(algebra::rotation_matrix(r)), r));
  }
  // homogeneous matrices too
  for (int i = 0; i < 4; ++i) {
    DualQuaternion m = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
    DualQuaternion back = algebra::from_homogeneous_matrix(algebra::homogeneous_matrix(m));
    CHECK((back == m || back == -m));
  }
}

TEST_CASE_METHOD(Rot, "from_rotation_matrix in doubles: accurate near 180°, tolerance 1e-9", "[rotation][matrix]") {
  // 180° − 1e-7 about (2, 3, 6)/7: the trace is near −1, so the trace pivot would lose digits
  double theta = std::numbers::pi - 1e-7;
  Quaternion want = algebra::axis_angle(algebra::make_vector(approx(2.0 / 7), approx(3.0 / 7), approx(6.0 / 7)),
                                        approx(theta));
  Quaternion got = algebra::from_rotation_matrix(algebra::rotation_matrix(want));
  CHECK_FALSE(got.is_exact());
  CHECK(close(got, want, 1e-15));
  CHECK(close(got.scalar(), std::cos(theta / 2), 1e-16));
  // entries off by 1e-12 pass; off by 1e-6 do not
  Matrix3 m;
  m << approx(1 + 1e-12), approx(0), approx(0), approx(0), approx(1), approx(0), approx(0), approx(0), approx(1);
  CHECK(close(algebra::from_rotation_matrix(m), quat(1, 0, 0, 0)));
  // off by about 1e-6 (a matrix printed with 6 decimals): the nearest rotation, with how far off
  m(0, 0) = approx(1 + 1e-6);
  CHECK(close(algebra::from_rotation_matrix(m), quat(1, 0, 0, 0), 1e-6));
  // (MᵀM − I)₀₀ = 2·10⁻⁶ + 10⁻¹², said once on the context's events
  std::vector<qc::diag::Event> said = m(0, 0).context().events.take();
  REQUIRE(said.size() == 1);
  CHECK(said[0].diagnostic.message ==
        "the matrix is 2e-06 away from a rotation; it is read as the rotation it approximates");
  // off by 1e-4: no rotation
  m(0, 0) = approx(1 + 1e-4);
  CHECK_THROWS_WITH(algebra::from_rotation_matrix(m),
                    "not a rotation matrix: MᵀM is 0.0002 away from the identity (up to 1e-05 is taken as rounding)");
}

TEST_CASE_METHOD(Rot, "non-rotations are rejected", "[rotation][matrix]") {
  CHECK_THROWS_WITH(algebra::from_rotation_matrix(mat3({1, 0, 0, 0, 1, 0, 0, 0, 2})),
                    "not a rotation matrix: MᵀM is 3 away from the identity (up to 1e-05 is taken as rounding)");
  CHECK_THROWS_WITH(algebra::from_rotation_matrix(mat3({1, 1, 0, 0, 1, 0, 0, 0, 1})),
                    "not a rotation matrix: MᵀM is 1 away from the identity (up to 1e-05 is taken as rounding)");
  CHECK_THROWS_WITH(algebra::from_rotation_matrix(mat3({1, 0, 0, 0, 1, 0, 0, 0, -1})),
                    "not a rotation matrix: determinant is -1 (a reflection)");
  CHECK_THROWS_WITH(algebra::from_rotation_matrix(mat3({0, 1, 0, 1, 0, 0, 0, 0, 1})),
                    "not a rotation matrix: determinant is -1 (a reflection)");
  Matrix4 m = algebra::homogeneous_matrix(DualQuaternion::translation(vec(1, 2, 3)));
  CHECK(algebra::from_homogeneous_matrix(m) == DualQuaternion::translation(vec(1, 2, 3)));
  m(3, 0) = n(1);
  CHECK_THROWS_WITH(algebra::from_homogeneous_matrix(m),
                    "not a homogeneous transform: the last row is not (0, 0, 0, 1)");
  m(3, 0) = n(0);
  m(0, 0) = n(2);
  CHECK_THROWS_WITH(algebra::from_homogeneous_matrix(m),
                    "not a rotation matrix: MᵀM is 3 away from the identity (up to 1e-05 is taken as rounding)");
}

// ---- axis, angle, rotation vector ----

TEST_CASE_METHOD(Rot, "axis and angle, exact, with the sign folded into the axis", "[rotation][axis]") {
  Quaternion r = about_z(pi() / n(2));
  CHECK(algebra::angle(r) == pi() / n(2));
  CHECK(algebra::angle(r).is_exact());
  CHECK(algebra::equal(algebra::axis(r), vec(0, 0, 1)));
  // −q is the same rotation
  CHECK(algebra::angle(-r) == pi() / n(2));
  CHECK(algebra::equal(algebra::axis(-r), vec(0, 0, 1)));
  // 270° about z is 90° about −z
  CHECK(algebra::angle(about_z(pi_times(3, 2))) == pi() / n(2));
  CHECK(algebra::equal(algebra::axis(about_z(pi_times(3, 2))), vec(0, 0, -1)));
  // 180° about (1, 2, 2)
  Quaternion h = algebra::axis_angle(vec(1, 2, 2), pi());
  CHECK(algebra::angle(h) == pi());
  CHECK(algebra::equal(algebra::axis(h), vec(q(1, 3), q(2, 3), q(2, 3))));
  // a non-unit quaternion: 3 + 3i is 90° about x
  CHECK(algebra::angle(quat(3, 3, 0, 0)) == pi() / n(2));
  CHECK(algebra::equal(algebra::axis(quat(3, 3, 0, 0)), vec(1, 0, 0)));
  // 1 + i + j + k is 120° about (1, 1, 1)/√3
  CHECK(algebra::angle(quat(1, 1, 1, 1)) == pi_times(2, 3));
  Number s = n(1) / sqrt(n(3));
  CHECK(algebra::equal(algebra::axis(quat(1, 1, 1, 1)), vec(s, s, s)));
  // the identity: angle 0, axis (1, 0, 0) by convention
  CHECK(algebra::angle(Quaternion::one(ctx)) == n(0));
  CHECK(algebra::equal(algebra::axis(Quaternion::one(ctx)), vec(1, 0, 0)));
  CHECK(algebra::angle(quat(-2, 0, 0, 0)) == n(0));
  CHECK_THROWS_AS(algebra::angle(quat(0, 0, 0, 0)), NumberError);
  CHECK_THROWS_AS(algebra::axis(quat(0, 0, 0, 0)), NumberError);
}

TEST_CASE_METHOD(Rot, "axis_angle(axis(q), angle(q)) turns points as q does", "[rotation][axis]") {
  Random rnd(ctx, 21);
  for (int i = 0; i < 10; ++i) {
    Quaternion r = rnd.rotation();
    Number a = algebra::angle(r);
    CHECK(compare(a, n(0)) >= 0);
    CHECK(compare(a, pi()) <= 0);
    Vector3 x = rnd.vector();
    Quaternion rebuilt = algebra::axis_angle(algebra::axis(r), a);
    CHECK(same_rotation(rebuilt, r));
    CHECK(algebra::equal(algebra::rotate(rebuilt, x), algebra::rotate(r, x)));
  }
}

TEST_CASE_METHOD(Rot, "rotation vectors", "[rotation][axis]") {
  CHECK(algebra::equal(algebra::rotvec(about_z(pi() / n(2))), vec(n(0), n(0), pi() / n(2))));
  CHECK(algebra::equal(algebra::rotvec(about_z(pi_times(3, 2))), vec(n(0), n(0), -pi() / n(2))));
  CHECK(algebra::equal(algebra::rotvec(Quaternion::one(ctx)), vec(0, 0, 0)));
  CHECK(algebra::from_rotvec(vec(n(0), n(0), pi() / n(2))) == about_z(pi() / n(2)));
  CHECK(algebra::from_rotvec(vec(n(0), -pi(), n(0))) == algebra::axis_angle(vec(0, -1, 0), pi()));
  CHECK(algebra::from_rotvec(vec(0, 0, 0)) == quat(1, 0, 0, 0));
  // (3, 4, 0)/5 · 1 rad: approximate angle, the exact axis survives in the rotation
  Quaternion r = algebra::from_rotvec(vec(q(3, 5), q(4, 5), n(0)));
  CHECK(close(r, Quaternion::from_components(approx(std::cos(0.5)), approx(0.6 * std::sin(0.5)),
                                             approx(0.8 * std::sin(0.5)), approx(0))));
  Random rnd(ctx, 22);
  for (int i = 0; i < 6; ++i) {
    Quaternion g = rnd.rotation();
    CHECK(same_rotation(algebra::from_rotvec(algebra::rotvec(g)), g));
  }
}

// ---- Euler angles ----

namespace {
const char* const k_sequences[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                                   "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
bool is_proper(const std::string& s) { return s[0] == s[2]; }
}  // namespace

TEST_CASE_METHOD(Rot, "from_euler against the elementary matrices, all 24 sequences", "[rotation][euler]") {
  Random rnd(ctx, 31);
  for (const char* seq : k_sequences) {
    std::string s = seq;
    INFO(s);
    Number a = pi_times(rnd.integer(-5, 6), 6), b = pi_times(rnd.integer(-5, 6), 6),
           c = pi_times(rnd.integer(-5, 6), 6);
    Matrix3 want = s[0] >= 'X' && s[0] <= 'Z'
                       ? mul3(elementary(s[0], a), elementary(s[1], b), elementary(s[2], c))   // intrinsic
                       : mul3(elementary(s[2], c), elementary(s[1], b), elementary(s[0], a));  // extrinsic
    CHECK(equal(algebra::rotation_matrix(algebra::from_euler(s, a, b, c)), want));
  }
  // intrinsic "XYZ" (a, b, c) is extrinsic "zyx" (c, b, a)
  Number a = pi_times(1, 3), b = pi_times(-1, 4), c = pi_times(5, 6);
  CHECK(algebra::from_euler("XYZ", a, b, c) == algebra::from_euler("zyx", c, b, a));
  CHECK(algebra::from_euler("ZXZ", a, b, c) == algebra::from_euler("zxz", c, b, a));
}

TEST_CASE_METHOD(Rot, "euler(from_euler(…)) gives the angles back exactly, all 24 sequences", "[rotation][euler]") {
  {
    auto e = algebra::euler(algebra::from_euler("ZYX", pi() / n(2), pi() / n(6), pi() / n(3)), "ZYX");
    CHECK(e.first == pi() / n(2));
    CHECK(e.second == pi() / n(6));
    CHECK(e.third == pi() / n(3));
    CHECK(e.first.is_exact());
    CHECK_FALSE(e.gimbal_lock);
  }
  Random rnd(ctx, 32);
  for (const char* seq : k_sequences) {
    std::string s = seq;
    bool proper = is_proper(s);
    for (int i = 0; i < 1; ++i) {
      // first and third in (−π, π]; second strictly inside its range, away from gimbal lock
      Number a = pi_times(rnd.integer(-11, 12), 12), c = pi_times(rnd.integer(-11, 12), 12);
      Number b = proper ? pi_times(rnd.integer(1, 11), 12) : pi_times(rnd.integer(-5, 5), 12);
      INFO(s << " " << a.to_double() << " " << b.to_double() << " " << c.to_double());
      auto e = algebra::euler(algebra::from_euler(s, a, b, c), s);
      CHECK_FALSE(e.gimbal_lock);
      CHECK(e.first == a);
      CHECK(e.second == b);
      CHECK(e.third == c);
    }
  }
}

TEST_CASE_METHOD(Rot, "Euler angles at gimbal lock: third = 0, first carries the rotation", "[rotation][euler]") {
  // ZYX with β = π/2: Ry(π/2) Rx(c) = Rz(−c) Ry(π/2), so the rotation is Rz(a − c) Ry(π/2)
  auto e = algebra::euler(algebra::from_euler("ZYX", pi() / n(3), pi() / n(2), pi() / n(6)), "ZYX");
  CHECK(e.gimbal_lock);
  CHECK(e.first == pi() / n(6));
  CHECK(e.second == pi() / n(2));
  CHECK(e.third == n(0));
  // ZXZ with β = 0 is Rz(a + c)
  e = algebra::euler(algebra::from_euler("ZXZ", pi() / n(3), n(0), pi() / n(4)), "ZXZ");
  CHECK(e.gimbal_lock);
  CHECK(e.first == pi_times(7, 12));
  CHECK(e.second == n(0));
  CHECK(e.third == n(0));
  // the identity in every sequence
  for (const char* seq : k_sequences) {
    auto id = algebra::euler(Quaternion::one(ctx), seq);
    INFO(seq);
    CHECK(id.first == n(0));
    CHECK(id.second == n(0));
    CHECK(id.third == n(0));
    CHECK(id.gimbal_lock == is_proper(seq));
  }
  // every sequence at both locks: the angles rebuild the rotation
  Random rnd(ctx, 33);
  for (const char* seq : k_sequences) {
    std::string s = seq;
    bool proper = is_proper(s);
    for (int lock = 0; lock < 2; ++lock) {
      Number b = proper ? (lock == 0 ? n(0) : pi()) : (lock == 0 ? pi() / n(2) : -pi() / n(2));
      Number a = pi_times(rnd.integer(-5, 6), 6), c = pi_times(rnd.integer(-5, 6), 6);
      INFO(s << " " << a.to_double() << " " << b.to_double() << " " << c.to_double());
      Quaternion r = algebra::from_euler(s, a, b, c);
      auto got = algebra::euler(r, s);
      CHECK(got.gimbal_lock);
      CHECK(got.second == b);
      // the third returned angle is zeroed, intrinsic or extrinsic, as SciPy's as_euler does
      CHECK(got.third == n(0));
      CHECK(compare(got.first, -pi()) > 0);
      CHECK(compare(got.first, pi()) <= 0);
      CHECK(compare(got.third, -pi()) > 0);
      CHECK(compare(got.third, pi()) <= 0);
      CHECK(same_rotation(algebra::from_euler(s, got.first, got.second, got.third), r));
    }
  }
}

TEST_CASE_METHOD(Rot, "Euler angles of approximate rotations, near and at gimbal lock", "[rotation][euler]") {
  Quaternion r = algebra::from_euler("XYZ", approx(0.3), approx(-1.2), approx(2.5));
  auto e = algebra::euler(r, "XYZ");
  CHECK_FALSE(e.gimbal_lock);
  CHECK(close(e.first, 0.3));
  CHECK(close(e.second, -1.2));
  CHECK(close(e.third, 2.5));
  // β = 10⁻¹³ is not 0: the ball of sin β excludes 0, so the angles are resolved (a fixed 1e-9
  // tolerance took this for the lock); β = 0 itself is the lock
  e = algebra::euler(algebra::from_euler("zxz", approx(0.3), approx(1e-13), approx(0.4)), "zxz");
  CHECK_FALSE(e.gimbal_lock);
  CHECK(close(e.first, 0.3, 1e-9));
  CHECK(close(e.third, 0.4, 1e-9));
  e = algebra::euler(algebra::from_euler("zxz", approx(0.3), approx(0.0), approx(0.4)), "zxz");
  CHECK(e.gimbal_lock);
  CHECK(close(e.first, 0.7));  // extrinsic too: the third returned angle is 0, as in SciPy
  CHECK(close(e.third, 0.0));
  // just off the lock (|cos β| ≈ 1e-6): the angles are still resolved
  e = algebra::euler(algebra::from_euler("ZYX", approx(0.5), approx(std::numbers::pi / 2 - 1e-6), approx(0.25)), "ZYX");
  CHECK_FALSE(e.gimbal_lock);
  CHECK(close(e.first, 0.5, 1e-8));
  CHECK(close(e.second, std::numbers::pi / 2 - 1e-6, 1e-12));
  CHECK(close(e.third, 0.25, 1e-8));
}

TEST_CASE_METHOD(Rot, "bad Euler sequences are errors", "[rotation][euler]") {
  Number a = n(0);
  for (const char* bad : {"XYY", "XXZ", "XyZ", "XY", "XYZX", "", "abc", "XWZ", "xyy"}) {
    INFO(bad);
    CHECK_THROWS_AS(algebra::from_euler(bad, a, a, a), NumberError);
    CHECK_THROWS_AS(algebra::euler(Quaternion::one(ctx), bad), NumberError);
  }
  CHECK_THROWS_WITH(algebra::euler(Quaternion::one(ctx), "XYY"),
                    "not an Euler sequence: 'XYY' (expected three of x, y, z, all upper case for intrinsic or all "
                    "lower case for extrinsic, with no axis twice in a row)");
}

// ---- exp, log, pow ----

TEST_CASE_METHOD(Rot, "exp and log of quaternions", "[rotation][exp]") {
  // exp((0, θ/2 ẑ)) is the rotation by θ about z
  CHECK(algebra::exp(Quaternion::pure(vec(n(0), n(0), pi() / n(4)))) == about_z(pi() / n(2)));
  CHECK(algebra::exp(Quaternion::pure(vec(n(0), n(0), pi() / n(4)))).is_exact());
  CHECK(algebra::exp(quat(0, 0, 0, 0)) == quat(1, 0, 0, 0));
  CHECK(algebra::exp(Quaternion::pure(vec(n(0), pi(), n(0)))) == quat(-1, 0, 0, 0));
  // e^a is approximate
  Quaternion e1 = algebra::exp(Quaternion(n(1), vec(n(0), n(0), pi() / n(2))));
  CHECK_FALSE(e1.is_exact());
  CHECK(close(e1, Quaternion::from_components(approx(0), approx(0), approx(0), approx(std::exp(1.0)))));
  CHECK(close(algebra::exp(quat(2, 0, 0, 0)).scalar(), std::exp(2.0)));
  // log: the inverse of exp for unit quaternions, exact
  CHECK(algebra::log(about_z(pi() / n(2))) == Quaternion::pure(vec(n(0), n(0), pi() / n(4))));
  CHECK(algebra::log(about_z(pi() / n(2))).is_exact());
  CHECK(algebra::log(quat(1, 0, 0, 0)) == quat(0, 0, 0, 0));
  CHECK(algebra::log(quat(-1, 0, 0, 0)) == Quaternion(n(0), vec(pi(), n(0), n(0))));
  CHECK(algebra::log(quat(0, 0, 1, 0)) == Quaternion(n(0), vec(n(0), pi() / n(2), n(0))));
  // log(2 + 2i) = (ln √8, π/4 î)
  Quaternion l = algebra::log(quat(2, 2, 0, 0));
  CHECK_FALSE(l.is_exact());
  CHECK(close(
      l, Quaternion::from_components(approx(0.5 * std::log(8.0)), approx(std::numbers::pi / 4), approx(0), approx(0))));
  CHECK_THROWS_AS(algebra::log(quat(0, 0, 0, 0)), NumberError);
  // exp(log q) = q for random rational q
  Random rnd(ctx, 41);
  for (int i = 0; i < 8; ++i) {
    Quaternion g = rnd.nonzero_quaternion();
    CHECK(close(algebra::exp(algebra::log(g)), g, 1e-12 * (1 + g.norm().to_double())));
  }
}

TEST_CASE_METHOD(Rot, "powers of quaternions", "[rotation][pow]") {
  Quaternion z90 = about_z(pi() / n(2));
  CHECK(algebra::pow(z90, q(1, 2)) == about_z(pi() / n(4)));
  CHECK(algebra::pow(z90, q(1, 2)).is_exact());
  CHECK(algebra::pow(z90, q(-1, 3)) == about_z(-pi() / n(6)));
  // ‖4 z90‖^(1/2) = 2
  CHECK(algebra::pow(n(4) * z90, q(1, 2)) == n(2) * about_z(pi() / n(4)));
  // i^(1/2) = 90° about x
  CHECK(algebra::pow(quat(0, 1, 0, 0), q(1, 2)) == about_x(pi() / n(2)));
  // (−1)^(1/2) takes the axis (1, 0, 0)
  CHECK(algebra::pow(quat(-1, 0, 0, 0), q(1, 2)) == quat(0, 1, 0, 0));
  CHECK(algebra::pow(quat(0, 0, 0, 0), n(2)) == quat(0, 0, 0, 0));
  CHECK(algebra::pow(quat(0, 0, 0, 0), n(0)) == quat(1, 0, 0, 0));
  CHECK_THROWS_AS(algebra::pow(quat(0, 0, 0, 0), n(-1)), NumberError);
  CHECK_THROWS_AS(algebra::pow(quat(0, 0, 0, 0), q(1, 2)), NumberError);
  // integer powers are exact products, for any exact q
  Random rnd(ctx, 42);
  for (int i = 0; i < 6; ++i) {
    Quaternion g = rnd.nonzero_quaternion();
    CHECK(algebra::pow(g, n(3)) == g * g * g);
    CHECK(algebra::pow(g, n(-2)) == (g * g).inverse());
    CHECK(algebra::pow(g, n(0)) == quat(1, 0, 0, 0));
    // (q^(1/3))³ = q, approximate unless the angle is a multiple of π
    Quaternion r = algebra::pow(g, q(1, 3));
    CHECK(close(r * r * r, g, 1e-12 * (1 + g.norm2().to_double())));
  }
  // an approximate exponent
  CHECK(close(algebra::pow(z90, approx(0.5)), about_z(pi() / n(4))));
}

// ---- interpolation ----

TEST_CASE_METHOD(Rot, "slerp: exact values, endpoints and the shortest path", "[rotation][slerp]") {
  Quaternion one = Quaternion::one(ctx), z90 = about_z(pi() / n(2));
  CHECK(algebra::slerp(one, z90, q(1, 2)) == about_z(pi() / n(4)));
  CHECK(algebra::slerp(one, z90, q(1, 3)) == about_z(pi() / n(6)));
  CHECK(algebra::slerp(one, z90, n(0)) == one);
  CHECK(algebra::slerp(one, z90, n(1)) == z90);
  // −z90 is the same rotation: the path still turns by 90°, not 270°
  CHECK(algebra::slerp(one, -z90, q(1, 2)) == about_z(pi() / n(4)));
  // antipodal quaternions: the path stays put
  CHECK(algebra::slerp(z90, -z90, q(1, 2)) == z90);
  // 180° apart as rotations (⟨q0, q1⟩ = 0)
  CHECK(algebra::slerp(one, quat(0, 1, 0, 0), q(1, 2)) == about_x(pi() / n(2)));
  // non-unit input is normalised
  CHECK(algebra::slerp(n(3) * one, n(5) * z90, q(1, 2)) == about_z(pi() / n(4)));
  CHECK_THROWS_AS(algebra::slerp(quat(0, 0, 0, 0), z90, q(1, 2)), NumberError);
}

TEST_CASE_METHOD(Rot, "slerp: unit norm and constant angular speed on random paths", "[rotation][slerp]") {
  Random rnd(ctx, 51);
  const Number ts[] = {q(1, 4), q(1, 3), q(1, 2), q(3, 4)};
  for (int i = 0; i < 5; ++i) {
    Quaternion q0 = rnd.rotation(), q1 = rnd.rotation();
    Number full = algebra::angle(q0.conj() * q1);
    CHECK(algebra::slerp(q0, q1, n(0)) == q0);
    CHECK(same_rotation(algebra::slerp(q0, q1, n(1)), q1));
    for (const Number& t : ts) {
      Quaternion s = algebra::slerp(q0, q1, t);
      CHECK(close(s.norm2(), 1.0));
      CHECK(close(algebra::angle(q0.conj() * s), t * full));
    }
  }
}

TEST_CASE_METHOD(Rot, "slerp of nearly equal approximate rotations falls back to nlerp", "[rotation][slerp]") {
  Vector3 z = algebra::make_vector(approx(0), approx(0), approx(1));
  Quaternion q0 = algebra::axis_angle(z, approx(0.3)), q1 = algebra::axis_angle(z, approx(0.3 + 1e-11));
  Quaternion s = algebra::slerp(q0, q1, q(1, 2));
  CHECK_FALSE(s.is_exact());
  CHECK(close(s.norm2(), 1.0, 1e-15));
  CHECK(close(s, algebra::axis_angle(z, approx(0.3 + 0.5e-11)), 1e-15));
  // identical approximate inputs
  CHECK(close(algebra::slerp(q0, q0, q(1, 3)), q0, 1e-15));
  // far apart in doubles: still slerp
  CHECK(close(algebra::slerp(q0, algebra::axis_angle(z, approx(1.3)), q(1, 4)), algebra::axis_angle(z, approx(0.55))));
}

TEST_CASE_METHOD(Rot, "nlerp and squad", "[rotation][slerp]") {
  Quaternion one = Quaternion::one(ctx), z90 = about_z(pi() / n(2));
  // the midpoint of nlerp is the midpoint of slerp
  CHECK(algebra::nlerp(one, z90, q(1, 2)) == about_z(pi() / n(4)));
  CHECK(algebra::nlerp(one, z90, n(0)) == one);
  CHECK(algebra::nlerp(one, z90, n(1)) == z90);
  // (3/4 + 1/4 i) / ‖…‖ = (3 + i)/√10
  Number r10 = sqrt(n(10));
  CHECK(algebra::nlerp(one, quat(0, 1, 0, 0), q(1, 4)) == Quaternion(n(3) / r10, vec(n(1) / r10, n(0), n(0))));
  CHECK(algebra::nlerp(one, -z90, q(1, 2)) == about_z(pi() / n(4)));
  CHECK_THROWS_AS(algebra::nlerp(one, quat(0, 0, 0, 0), q(1, 2)), NumberError);
  // squad: slerp(slerp(1, z90, 1/2), slerp(1, z180, 1/2), 1/2) = slerp(z(π/4), z(π/2), 1/2) = z(3π/8)
  Quaternion z180 = about_z(pi());
  CHECK(algebra::squad(one, z90, one, z180, q(1, 2)) == about_z(pi_times(3, 8)));
  // at t = 1/4 the blend is 2t(1 − t) = 3/8: slerp(z(π/8), z(π/4), 3/8) = z(11π/64), checked in doubles
  CHECK(close(algebra::squad(one, z90, one, z180, q(1, 4)), about_z(approx(11 * std::numbers::pi / 64))));
  CHECK(algebra::squad(one, z90, about_x(pi() / n(3)), z180, n(0)) == one);
  CHECK(algebra::squad(one, z90, about_x(pi() / n(3)), z180, n(1)) == z90);
  // with s0 = q0 and s1 = q1 squad is slerp
  CHECK(algebra::squad(one, z90, one, z90, q(1, 4)) == about_z(pi() / n(8)));
}

// ---- dual quaternions ----

TEST_CASE_METHOD(Rot, "screw parameters of hand-built motions", "[rotation][screw]") {
  // 90° about the line through p = (1, 0, 0) along z: T_p R T_−p, moment p × ẑ = (0, −1, 0)
  Vector3 p = vec(1, 0, 0);
  DualQuaternion r = DualQuaternion::translation(p) * DualQuaternion::rotation(about_z(pi() / n(2))) *
                     DualQuaternion::translation(vec(-1, 0, 0));
  auto s = algebra::screw(r);
  CHECK(algebra::equal(s.axis, vec(0, 0, 1)));
  CHECK(s.angle == pi() / n(2));
  CHECK(s.displacement == n(0));
  CHECK(algebra::equal(s.moment, vec(0, -1, 0)));
  // the same followed by 3 along z
  s = algebra::screw(DualQuaternion::translation(vec(0, 0, 3)) * r);
  CHECK(s.angle == pi() / n(2));
  CHECK(s.displacement == n(3));
  CHECK(algebra::equal(s.moment, vec(0, -1, 0)));
  // a pure translation by (0, 3, 4)
  s = algebra::screw(DualQuaternion::translation(vec(0, 3, 4)));
  CHECK(algebra::equal(s.axis, vec(n(0), q(3, 5), q(4, 5))));
  CHECK(s.angle == n(0));
  CHECK(s.displacement == n(5));
  CHECK(algebra::equal(s.moment, vec(0, 0, 0)));
  // the identity, and a non-unit multiple of r
  s = algebra::screw(dual_one());
  CHECK(algebra::equal(s.axis, vec(1, 0, 0)));
  CHECK(s.angle == n(0));
  CHECK(s.displacement == n(0));
  CHECK(algebra::screw(n(-2) * r).angle == pi() / n(2));
  CHECK(algebra::equal(algebra::screw(n(-2) * r).moment, vec(0, -1, 0)));
  CHECK(algebra::from_screw(algebra::screw(r)) == r);
  CHECK_THROWS_AS(algebra::screw(DualQuaternion(quat(0, 0, 0, 0), quat(0, 1, 0, 0))), NumberError);
}

TEST_CASE_METHOD(Rot, "from_screw(screw(d)) = d and the moment is p × axis for random motions", "[rotation][screw]") {
  Random rnd(ctx, 61);
  for (int i = 0; i < 6; ++i) {
    DualQuaternion d = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
    if (d.real().scalar().sign() < 0) d = -d;
    auto s = algebra::screw(d);
    CHECK(close(algebra::from_screw(s), d));
    CHECK(close(algebra::dot(s.axis, s.moment), 0.0));
    CHECK(close(algebra::dot(s.axis, s.axis), 1.0));
  }
}

TEST_CASE_METHOD(Rot, "powers of dual quaternions and sclerp", "[rotation][screw]") {
  DualQuaternion r = DualQuaternion::translation(vec(1, 0, 0)) * DualQuaternion::rotation(about_z(pi() / n(2))) *
                     DualQuaternion::translation(vec(-1, 0, 0));
  DualQuaternion up = DualQuaternion::translation(vec(0, 0, 4));
  // the half screw: 45° about the same line, half the displacement
  DualQuaternion half = DualQuaternion::translation(vec(0, 0, 2)) * DualQuaternion::translation(vec(1, 0, 0)) *
                        DualQuaternion::rotation(about_z(pi() / n(4))) * DualQuaternion::translation(vec(-1, 0, 0));
  CHECK(algebra::pow(up * r, q(1, 2)) == half);
  CHECK(algebra::pow(up * r, q(1, 2)).is_exact());
  CHECK(algebra::pow(up * r, n(2)) == up * r * up * r);
  CHECK(algebra::pow(up * r, n(-1)) == (up * r).inverse());
  CHECK(algebra::pow(up, q(1, 4)) == DualQuaternion::translation(vec(0, 0, 1)));
  CHECK(algebra::pow(half, n(2)) == up * r);
  // sclerp: endpoints, the midpoint, translations interpolate linearly
  CHECK(algebra::sclerp(dual_one(), up * r, q(1, 2)) == half);
  CHECK(algebra::sclerp(r, up * r, n(0)) == r);
  CHECK(algebra::sclerp(r, up * r, n(1)) == up * r);
  CHECK(algebra::sclerp(DualQuaternion::translation(vec(2, 0, 0)), DualQuaternion::translation(vec(0, 4, 6)),
                        q(1, 4)) == DualQuaternion::translation(vec(q(3, 2), n(1), q(3, 2))));
  // the shortest path: −d is the same motion
  CHECK(algebra::sclerp(dual_one(), -(up * r), q(1, 2)) == half);
  // the point on the axis stays on it, moving up at constant speed
  Vector3 on_axis =
      algebra::transform(algebra::sclerp(dual_one(), up * r, q(1, 4)), DualQuaternion::point(vec(1, 0, 0)))
          .dual()
          .vector();
  CHECK(algebra::equal(on_axis, vec(1, 0, 1)));
  // a random pair: d(t) = d0 (d0⁻¹ d1)^t passes the endpoints
  Random rnd(ctx, 62);
  DualQuaternion d0 = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
  DualQuaternion d1 = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
  DualQuaternion end = algebra::sclerp(d0, d1, approx(1.0));
  CHECK((close(end, d1) || close(end, -d1)));
  DualQuaternion mid = algebra::sclerp(d0, d1, q(1, 2));
  CHECK((close(mid * d0.conj_quaternion() * mid, d1) || close(mid * d0.conj_quaternion() * mid, -d1)));
}

TEST_CASE_METHOD(Rot, "Denavit–Hartenberg links", "[rotation][dh]") {
  // the textbook matrix [[cθ, −sθ cα, sθ sα, a cθ], [sθ, cθ cα, −cθ sα, a sθ], [0, sα, cα, d], [0, 0, 0, 1]]
  Number th = pi() / n(3), al = pi() / n(4), a = n(2), d = n(5);
  Number ct = cos(th), st = sin(th), ca = cos(al), sa = sin(al);
  Matrix4 want;
  want << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, n(0), sa, ca, d, n(0), n(0), n(0), n(1);
  CHECK(equal(algebra::homogeneous_matrix(algebra::dh(th, d, a, al)), want));
  // a two-link planar arm, θ1 = π/6, θ2 = π/3, lengths 2 and 1: the end point is
  // (2 cos 30° + cos 90°, 2 sin 30° + sin 90°, 0) = (√3, 2, 0)
  DualQuaternion arm = algebra::dh(pi() / n(6), n(0), n(2), n(0)) * algebra::dh(pi() / n(3), n(0), n(1), n(0));
  Vector3 tip = algebra::transform(arm, DualQuaternion::point(vec(0, 0, 0))).dual().vector();
  CHECK(algebra::equal(tip, vec(sqrt(n(3)), n(2), n(0))));
  Matrix4 m = algebra::homogeneous_matrix(arm);
  CHECK(algebra::equal(vec(m(0, 3), m(1, 3), m(2, 3)), vec(sqrt(n(3)), n(2), n(0))));
  // the end frame is turned by θ1 + θ2 = 90° about z
  CHECK(same_rotation(arm.real(), about_z(pi() / n(2))));
  // α and d: (0, 1, 0) in the link frame is (0, 0, 1) + (0, 0, 3)
  Vector3 y = algebra::transform(algebra::dh(n(0), n(3), n(0), pi() / n(2)), DualQuaternion::point(vec(0, 1, 0)))
                  .dual()
                  .vector();
  CHECK(algebra::equal(y, vec(0, 0, 4)));
}

TEST_CASE_METHOD(Rot, "gimbal lock as SciPy resolves it, for intrinsic and extrinsic sequences", "[rotation][euler]") {
  // SciPy 1.10: Rotation.from_euler(seq, [0.4, b, 0.9]).as_euler(seq) with b at the lock gives
  // these first angles and a third angle of 0
  struct Case {
    const char* seq;
    double b, first;
  } cases[] = {{"xyz", M_PI / 2, -0.5}, {"zyx", M_PI / 2, 1.3}, {"xzy", M_PI / 2, 1.3}, {"zxz", 0, 1.3},
               {"xyx", 0, 1.3},         {"ZYX", M_PI / 2, -0.5}, {"XYZ", M_PI / 2, 1.3}, {"ZXZ", 0, 1.3}};
  for (const Case& c : cases) {
    INFO(c.seq);
    // the pitch as a ball that contains π/2 (or 0) itself: the double nearest π/2 is 6e-17 off
    // the lock, and the ball rule resolves its angles (0.4, 0.9) instead
    Number b = c.b == 0 ? approx(0.0) : (pi() / n(2)).to_approximate();
    auto e = algebra::euler(algebra::from_euler(c.seq, approx(0.4), b, approx(0.9)), c.seq);
    CHECK(e.gimbal_lock);
    CHECK(close(e.first, c.first, 1e-12));
    CHECK(close(e.second, c.b, 1e-12));
    CHECK(close(e.third, 0.0, 1e-12));
    auto off =
        algebra::euler(algebra::from_euler(c.seq, approx(0.4), approx(c.b == 0 ? 1e-15 : c.b), approx(0.9)), c.seq);
    CHECK_FALSE(off.gimbal_lock);
    CHECK(close(off.first, 0.4, 1e-6));
    CHECK(close(off.third, 0.9, 1e-6));
  }
}

TEST_CASE_METHOD(Rot, "modified Denavit–Hartenberg links", "[rotation][dh]") {
  // Craig's matrix [[cθ, −sθ, 0, a], [sθ cα, cθ cα, −sα, −sα d], [sθ sα, cθ sα, cα, cα d], [0, 0, 0, 1]]
  Number th = pi() / n(3), al = pi() / n(4), a = n(2), d = n(5);
  Number ct = cos(th), st = sin(th), ca = cos(al), sa = sin(al);
  Matrix4 want;
  want << ct, -st, n(0), a, st * ca, ct * ca, -sa, -sa * d, st * sa, ct * sa, ca, ca * d, n(0), n(0), n(0), n(1);
  CHECK(equal(algebra::homogeneous_matrix(algebra::mdh(al, a, th, d)), want));
  // a standard chain is the modified chain of the same table moved down one row, times the last
  // row's Trans_x(a) Rot_x(α): dh(θ1, d1, a1, α1) dh(θ2, d2, a2, α2) = mdh(0, 0, θ1, d1)
  // mdh(α1, a1, θ2, d2) dh(0, 0, a2, α2)
  Number t1 = pi() / n(6), t2 = -pi() / n(4), a1 = q(3, 10), a2 = q(1, 4), d1 = q(1, 2), d2 = n(0);
  Number al1 = pi() / n(2), al2 = -pi() / n(3);
  DualQuaternion standard = algebra::dh(t1, d1, a1, al1) * algebra::dh(t2, d2, a2, al2);
  DualQuaternion modified = algebra::mdh(n(0), n(0), t1, d1) * algebra::mdh(al1, a1, t2, d2) *
                            algebra::dh(n(0), n(0), a2, al2);
  CHECK(equal(algebra::homogeneous_matrix(modified), algebra::homogeneous_matrix(standard)));
}
