// Property tests of the algebra over seeded random rational quaternions and dual quaternions, with
// exact equality: associativity, the multiplicative norm, inverses, the conjugate of a product,
// rotations (R_q preserves norms, R_p ∘ R_q = R_pq), the transform F_q̌(x̌) = q̌ x̌ q̌̄ acting as a
// rotation, as a translation and as their composition. The generator is std::mt19937 with a fixed
// seed, reduced by % rather than through a distribution, so every platform draws the same cases.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "algebra/algebra.hpp"

namespace {

using qc::algebra::DualQuaternion;
using qc::algebra::Quaternion;
using qc::algebra::Vector3;
using qc::number::Context;
using qc::number::Number;
namespace algebra = qc::algebra;

constexpr int k_cases = 50;

class Random {
 public:
  Random(Context& ctx, std::uint32_t seed) : ctx_(ctx), gen_(seed) {}

  long integer(long lo, long hi) { return lo + static_cast<long>(gen_() % static_cast<std::uint32_t>(hi - lo + 1)); }
  // p/q with |p| ≤ 20, 1 ≤ q ≤ 9
  Number rational() { return Number::rational(ctx_, integer(-20, 20), integer(1, 9)); }
  Vector3 vector() { return algebra::make_vector(rational(), rational(), rational()); }
  Vector3 nonzero_vector() {
    for (;;) {
      Vector3 v = vector();
      if (!algebra::is_zero(v)) return v;
    }
  }
  Quaternion quaternion() { return Quaternion(rational(), vector()); }
  Quaternion nonzero_quaternion() {
    for (;;) {
      Quaternion q = quaternion();
      if (!q.is_zero()) return q;
    }
  }
  DualQuaternion dual_quaternion() { return DualQuaternion(quaternion(), quaternion()); }
  DualQuaternion invertible_dual_quaternion() { return DualQuaternion(nonzero_quaternion(), quaternion()); }
  // θ = kπ/6 with k in 0..11: cos and sin of θ/2 = kπ/12 are exact radicals
  Number angle() { return Number::pi(ctx_) * Number::rational(ctx_, integer(0, 11), 6); }
  // a unit quaternion: the rotation by a random angle about a random rational axis
  Quaternion rotation() { return algebra::axis_angle(nonzero_vector(), angle()); }

 private:
  Context& ctx_;
  std::mt19937 gen_;
};

DualQuaternion dual_one(Context& ctx) {
  return DualQuaternion(Quaternion::one(ctx), Quaternion::real(Number::integer(ctx, 0)));
}

}  // namespace

TEST_CASE("quaternion multiplication is associative", "[algebra][property]") {
  Context ctx;
  Random rnd(ctx, 1);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion p = rnd.quaternion(), q = rnd.quaternion(), r = rnd.quaternion();
    CHECK((p * q) * r == p * (q * r));
  }
}

TEST_CASE("the norm is multiplicative", "[algebra][property]") {
  Context ctx;
  Random rnd(ctx, 2);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion p = rnd.quaternion(), q = rnd.quaternion();
    CHECK((p * q).norm2() == p.norm2() * q.norm2());
    // ‖q‖² = q q̄, a real quaternion
    CHECK(q * q.conj() == Quaternion::real(q.norm2()));
  }
}

TEST_CASE("q q⁻¹ = q⁻¹ q = 1", "[algebra][property]") {
  Context ctx;
  Random rnd(ctx, 3);
  Quaternion one = Quaternion::one(ctx);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion q = rnd.nonzero_quaternion();
    CHECK(q * q.inverse() == one);
    CHECK(q.inverse() * q == one);
  }
}

TEST_CASE("the conjugate of a product is the reversed product of conjugates", "[algebra][property]") {
  Context ctx;
  Random rnd(ctx, 4);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion p = rnd.quaternion(), q = rnd.quaternion();
    CHECK((p * q).conj() == q.conj() * p.conj());
  }
}

TEST_CASE("R_q preserves the norm and R_p ∘ R_q = R_pq", "[algebra][property][rotation]") {
  Context ctx;
  Random rnd(ctx, 5);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion p = rnd.nonzero_quaternion(), q = rnd.nonzero_quaternion();
    Vector3 x = rnd.vector();
    Vector3 y = algebra::rotate(q, x);
    CHECK(algebra::dot(y, y) == algebra::dot(x, x));
    CHECK(algebra::equal(algebra::rotate(p, y), algebra::rotate(p * q, x)));
    // the real part of q x q⁻¹ is zero: the result is again a point of ℝ³
    CHECK(algebra::rotate(q, Quaternion::pure(x)).scalar().is_zero());
  }
}

TEST_CASE("F of a rotation acts on a point as R_q", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 6);
  for (int i = 0; i < k_cases; ++i) {
    Quaternion q = rnd.rotation();
    REQUIRE(q.norm2() == Number::integer(ctx, 1));
    Vector3 x = rnd.vector();
    DualQuaternion moved = algebra::transform(DualQuaternion::rotation(q), DualQuaternion::point(x));
    CHECK(moved == DualQuaternion::point(algebra::rotate(q, x)));
  }
  CHECK(ctx.events.pending().empty());
}

TEST_CASE("F of a translation adds T", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 7);
  for (int i = 0; i < k_cases; ++i) {
    Vector3 x = rnd.vector(), t = rnd.vector();
    Vector3 sum = x + t;
    CHECK(algebra::transform(DualQuaternion::translation(t), DualQuaternion::point(x)) == DualQuaternion::point(sum));
  }
}

TEST_CASE("transforms compose as products of unit dual quaternions", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 8);
  DualQuaternion one = dual_one(ctx);
  for (int i = 0; i < k_cases; ++i) {
    // a = T_a R_a (rotate, then translate); b likewise
    Quaternion ra = rnd.rotation();
    Vector3 ta = rnd.vector();
    DualQuaternion a = DualQuaternion::translation(ta) * DualQuaternion::rotation(ra);
    DualQuaternion b = DualQuaternion::translation(rnd.vector()) * DualQuaternion::rotation(rnd.rotation());
    // unit: q̌ times its quaternion conjugate is 1
    CHECK(a * a.conj_quaternion() == one);
    DualQuaternion x = DualQuaternion::point(rnd.vector());
    DualQuaternion bx = algebra::transform(b, x);
    CHECK(algebra::transform(a, bx) == algebra::transform(a * b, x));
    // and a alone moves x to R_a(x) + T_a
    Vector3 px = x.dual().vector();
    Vector3 want = algebra::rotate(ra, px) + ta;
    CHECK(algebra::transform(a, x) == DualQuaternion::point(want));
  }
  CHECK(ctx.events.pending().empty());
}

TEST_CASE("dual-quaternion multiplication is associative", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 9);
  for (int i = 0; i < k_cases; ++i) {
    DualQuaternion p = rnd.dual_quaternion(), q = rnd.dual_quaternion(), r = rnd.dual_quaternion();
    CHECK((p * q) * r == p * (q * r));
  }
}

TEST_CASE("p̌ p̌⁻¹ = p̌⁻¹ p̌ = 1", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 10);
  DualQuaternion one = dual_one(ctx);
  for (int i = 0; i < k_cases; ++i) {
    DualQuaternion p = rnd.invertible_dual_quaternion();
    CHECK(p * p.inverse() == one);
    CHECK(p.inverse() * p == one);
  }
}

TEST_CASE("the combined conjugate reverses products", "[algebra][property][dual]") {
  Context ctx;
  Random rnd(ctx, 11);
  for (int i = 0; i < k_cases; ++i) {
    DualQuaternion p = rnd.dual_quaternion(), q = rnd.dual_quaternion();
    CHECK((p * q).conj_combined() == q.conj_combined() * p.conj_combined());
    CHECK((p * q).conj_quaternion() == q.conj_quaternion() * p.conj_quaternion());
    CHECK((p * q).conj_dual() == p.conj_dual() * q.conj_dual());
  }
}
