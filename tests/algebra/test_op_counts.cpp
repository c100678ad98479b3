// Operation counts against hand counts of each formula, and the scoping of the counter.
//
// Hand counts (by the formula, whatever the values):
//   ⟨v, u⟩ = v₁u₁ + v₂u₂ + v₃u₃                   3 mul, 2 add
//   v × u (three 2×2 differences)                  6 mul, 3 add
//   (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v×u)  ab + ⟨v,u⟩: 4 mul 3 add; a u, b v: 6 mul;
//                                                  v × u: 6 mul 3 add; two vector sums: 6 add
//                                                  = 16 mul, 12 add
//   3×3 product: 9 entries of 3 mul + 2 add         27 mul, 18 add
//   4×4 product: 16 entries of 4 mul + 3 add        64 mul, 48 add
//   dual product (pq, p qε + pε q): 3 products and a sum of 4  48 mul, 40 add
#include <catch2/catch.hpp>

#include "algebra/op_counts.hpp"
#include "algebra/rotation.hpp"

using namespace qc;
using algebra::CountScope;
using algebra::DualQuaternion;
using algebra::OpCounts;
using algebra::Quaternion;
using number::Number;

namespace {

struct Fixture {
  number::Context ctx;
  Number n(long v) { return Number::integer(ctx, v); }
  Quaternion p() { return Quaternion::from_components(n(1), n(2), n(3), n(4)); }
  Quaternion q() { return Quaternion::from_components(n(5), n(6), n(7), n(8)); }
  algebra::Vector3 x() { return algebra::make_vector(n(1), n(0), n(0)); }
  algebra::Matrix3 m() {
    algebra::Matrix3 a;
    a << n(2), n(0), n(1), n(1), n(3), n(0), n(0), n(1), n(4);
    return a;
  }
};

template <typename F>
OpCounts counted(F&& f) {
  CountScope scope;
  f();
  return scope.counts();
}

OpCounts ops(long mul, long add, long div = 0, long sqrt = 0, long trig = 0) { return {mul, add, div, sqrt, trig}; }

}  // namespace

TEST_CASE_METHOD(Fixture, "counts: each formula costs what a hand count of it says", "[algebra][counts]") {
  CHECK(counted([&] { (void)algebra::dot(x(), x()); }) == ops(3, 2));
  CHECK(counted([&] { (void)algebra::cross(x(), x()); }) == ops(6, 3));
  CHECK(counted([&] { (void)(p() * q()); }) == ops(16, 12));
  CHECK(counted([&] { (void)(p() + q()); }) == ops(0, 4));
  CHECK(counted([&] { (void)(n(3) * q()); }) == ops(4, 0));
  CHECK(counted([&] { (void)p().conj(); }) == ops(0, 0));
  CHECK(counted([&] { (void)p().norm2(); }) == ops(4, 3));
  CHECK(counted([&] { (void)p().norm(); }) == ops(4, 3, 0, 1));
  // q̄ / ‖q‖²: the norm's 4 mul + 3 add and one division a component
  CHECK(counted([&] { (void)p().inverse(); }) == ops(4, 3, 4));
  CHECK(counted([&] { (void)p().normalized(); }) == ops(4, 3, 4, 1));
  // q x q⁻¹: two products and an inverse
  CHECK(counted([&] { (void)algebra::rotate(p(), x()); }) == ops(36, 27, 4));
  // ‖v‖ (3 mul, 2 add, 1 sqrt), θ/2 and v/‖v‖ (4 div), cos and sin (2 trig), sin θ/2 v̂ (3 mul)
  CHECK(counted([&] { (void)algebra::axis_angle(x(), Number::pi(ctx)); }) == ops(6, 2, 4, 1, 2));
  CHECK(counted([&] { (void)algebra::multiply(m(), m()); }) == ops(27, 18));
  CHECK(counted([&] { (void)algebra::multiply(m(), x()); }) == ops(9, 6));
  algebra::Matrix4 h = algebra::Matrix4::Constant(n(1));
  CHECK(counted([&] { (void)algebra::multiply(h, h); }) == ops(64, 48));
  DualQuaternion d(p(), q());
  CHECK(counted([&] { (void)(d * d); }) == ops(48, 40));
  CHECK(counted([&] { (void)algebra::transform(d, d); }) == ops(96, 80));
  CHECK(counted([&] { (void)DualQuaternion::translation(x()); }) == ops(0, 0, 3));
  // t = 2 (v × x): 9 mul 3 add; x + a t + v × t: 9 mul 9 add
  CHECK(counted([&] { (void)algebra::rotate_unit(p(), x()); }) == ops(18, 12));
  // nine cofactors of 2 mul + 1 add, det from three of them (3 mul, 2 add), nine divisions
  CHECK(counted([&] { (void)algebra::inverse(m()); }) == ops(21, 11, 9));
  // three normalisations (3 mul 2 add 3 div 1 sqrt each), three projections (6 mul 5 add each)
  CHECK(counted([&] { (void)algebra::gram_schmidt(m()); }) == ops(27, 21, 9, 3));
}

TEST_CASE_METHOD(Fixture, "counts: the results of the new formulas are right", "[algebra][counts]") {
  Quaternion u = algebra::axis_angle(algebra::make_vector(n(0), n(0), n(1)), Number::pi(ctx) / n(2));
  algebra::Vector3 y = algebra::make_vector(n(1), n(2), n(3));
  CHECK(algebra::equal(algebra::rotate_unit(u, y), algebra::rotate(u, y)));
  algebra::Matrix3 a = m(), inv = algebra::inverse(a), id = algebra::multiply(a, inv);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) CHECK(id(i, j) == n(i == j ? 1 : 0));
  algebra::Matrix3 r = algebra::rotation_matrix(u) * n(2), g = algebra::gram_schmidt(r);
  CHECK(algebra::equal(g.col(0), algebra::rotation_matrix(u).col(0)));
  CHECK(algebra::equal(g.col(2), algebra::rotation_matrix(u).col(2)));
}

TEST_CASE_METHOD(Fixture, "counts: scopes nest, isolate and pause; nothing is counted outside one",
                 "[algebra][counts]") {
  OpCounts outer_counts;
  {
    CountScope outer;
    (void)(p() * q());
    {
      CountScope inner;
      (void)(p() * q());
      CHECK(inner.counts() == ops(16, 12));
    }
    CHECK(outer.counts() == ops(32, 24));  // the inner scope's counts went to it
    {
      CountScope apart(true);
      (void)(p() * q());
    }
    CHECK(outer.counts() == ops(32, 24));  // an isolated one's did not
    {
      algebra::PauseCounting pause;
      (void)(p() * q());
    }
    CHECK(outer.counts() == ops(32, 24));
    (void)(p() == q());  // a comparison counts nothing
    outer_counts = outer.counts();
  }
  CHECK(outer_counts == ops(32, 24));
  CHECK(algebra::detail::active_counts() == nullptr);  // no scope is left open
  (void)(p() * q());                                  // and with none, nothing is counted anywhere
  CountScope fresh;
  CHECK(fresh.counts() == ops(0, 0));
  CHECK(algebra::describe(ops(16, 12)) == "16 mul, 12 add");
  CHECK(algebra::describe(ops(0, 0)) == "no operations");
  CHECK(algebra::describe(ops(1, 2, 3, 4, 5)) == "1 mul, 2 add, 3 div, 4 sqrt, 5 trig");
}
