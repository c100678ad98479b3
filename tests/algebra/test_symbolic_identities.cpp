// The document's identities proved exactly, as polynomial identities in symbols: the algebra's
// formulas run unchanged on symbolic numbers, and == on symbolic values is identity as rational
// functions. Each identity is also checked to fail when it should (a wrong formula is not equal).
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>

#include "algebra/rotation.hpp"

namespace {

using qc::algebra::DualQuaternion;
using qc::algebra::Quaternion;
using qc::algebra::Vector3;
using qc::number::Context;
using qc::number::Number;
namespace algebra = qc::algebra;

struct Symbols {
  Context ctx;
  Number s(const std::string& name, int i) { return Number::symbol(ctx, name, std::to_string(i)); }
  Quaternion quaternion(const std::string& name) {
    Number w = s(name, 0), x = s(name, 1), y = s(name, 2), z = s(name, 3);
    return Quaternion::from_components(w, x, y, z);
  }
  Vector3 vector(const std::string& name) {
    Number x = s(name, 1), y = s(name, 2), z = s(name, 3);
    return algebra::make_vector(x, y, z);
  }
  DualQuaternion dual(const std::string& name) {
    Quaternion real = quaternion(name);
    return DualQuaternion(real, quaternion(name + "ε"));
  }
};

}  // namespace

TEST_CASE_METHOD(Symbols, "symbolic identities: the norm is multiplicative, ‖pq‖² = ‖p‖²‖q‖²", "[algebra][symbolic]") {
  Quaternion p = quaternion("p"), q = quaternion("q");
  CHECK((p * q).norm2() == p.norm2() * q.norm2());
  CHECK_FALSE((p + q).norm2() == p.norm2() + q.norm2());
}

TEST_CASE_METHOD(Symbols, "symbolic identities: conj(pq) = conj(q) conj(p), not conj(p) conj(q)",
                 "[algebra][symbolic]") {
  Quaternion p = quaternion("p"), q = quaternion("q");
  CHECK((p * q).conj() == q.conj() * p.conj());
  CHECK_FALSE((p * q).conj() == p.conj() * q.conj());
}

TEST_CASE_METHOD(Symbols, "symbolic identities: the product is associative and not commutative",
                 "[algebra][symbolic]") {
  Quaternion p = quaternion("p"), q = quaternion("q"), r = quaternion("r");
  CHECK((p * q) * r == p * (q * r));
  CHECK_FALSE(p * q == q * p);
  // (a, v)(b, u) − (b, u)(a, v) = (0, 2 v × u)
  Number a = Number::symbol(ctx, "a"), b = Number::symbol(ctx, "b");
  Vector3 v = vector("v"), u = vector("u");
  Quaternion commutator = Quaternion(a, v) * Quaternion(b, u) - Quaternion(b, u) * Quaternion(a, v);
  CHECK(commutator == Quaternion::pure(algebra::cross(v, u) * Number::integer(ctx, 2)));
  // and the product formula itself: (ab − ⟨v, u⟩, a u + b v + v × u)
  CHECK(Quaternion(a, v) * Quaternion(b, u) ==
        Quaternion(a * b - algebra::dot(v, u), Vector3(u * a + v * b + algebra::cross(v, u))));
}

TEST_CASE_METHOD(Symbols, "symbolic identities: q q⁻¹ = 1 and R_q preserves the norm", "[algebra][symbolic]") {
  Quaternion q = quaternion("q");
  CHECK(q * q.inverse() == Quaternion::one(ctx));
  Vector3 x = vector("x");
  Vector3 y = algebra::rotate(q, x);
  CHECK(algebra::dot(y, y) == algebra::dot(x, x));
  CHECK(algebra::equal(algebra::Vector3(algebra::rotation_matrix(q) * x), y));
}

TEST_CASE_METHOD(Symbols, "symbolic identities: F(trans(T), point(x)) = point(x + T)", "[algebra][symbolic]") {
  Vector3 x = vector("x"), t = vector("T");
  DualQuaternion moved = algebra::transform(DualQuaternion::translation(t), DualQuaternion::point(x));
  CHECK(moved == DualQuaternion::point(Vector3(x + t)));
  CHECK_FALSE(moved == DualQuaternion::point(Vector3(x + t + t)));
}

TEST_CASE_METHOD(Symbols, "symbolic identities: the dual-quaternion product formula, 16 symbols",
                 "[algebra][symbolic]") {
  DualQuaternion p = dual("p"), q = dual("q");
  // (p + ε pε)(q + ε qε) = p q + ε (p qε + pε q), componentwise from the quaternion formula
  DualQuaternion product = p * q;
  CHECK(product.real() == p.real() * q.real());
  CHECK(product.dual() == p.real() * q.dual() + p.dual() * q.real());
  // the combined conjugate reverses products: conj(p q) = conj(q) conj(p)
  CHECK((p * q).conj_combined() == q.conj_combined() * p.conj_combined());
  CHECK_FALSE(product.dual() == q.real() * p.dual() + q.dual() * p.real());
}

TEST_CASE_METHOD(Symbols, "symbolic identities: a unit q by assumption", "[algebra][symbolic]") {
  Quaternion q = quaternion("q");
  auto c = q.components();
  REQUIRE(qc::number::assume_unit(ctx, {c[0], c[1], c[2], c[3]}));
  CHECK(q.norm2().is_one());
  CHECK(q.inverse() == q.conj());
  algebra::Matrix3 m = algebra::rotation_matrix(q);
  // the familiar diagonal 1 − 2(q₂² + q₃²)
  Number one = Number::integer(ctx, 1), two = Number::integer(ctx, 2);
  CHECK(m(0, 0) == one - two * (c[2] * c[2] + c[3] * c[3]));
  // Mᵀ M = I under the assumption
  algebra::Matrix3 g = m.transpose() * m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) CHECK(g(i, j) == (i == j ? one : Number::integer(ctx, 0)));
}

TEST_CASE_METHOD(Symbols, "symbolic identities: subs of a product agrees with the exact product",
                 "[algebra][symbolic][property]") {
  Quaternion p = quaternion("p"), q = quaternion("q");
  Quaternion product = p * q.inverse();
  std::mt19937 gen(1216);
  auto rational = [&] {
    long a = static_cast<long>(gen() % 41) - 20, b = static_cast<long>(gen() % 9) + 1;
    return Number::rational(ctx, a, b);
  };
  auto pc = p.components(), qc_ = q.components();
  for (int i = 0; i < 25; ++i) {
    std::vector<std::pair<Number, Number>> bindings;
    std::array<Number, 4> pv, qv;
    for (int k = 0; k < 4; ++k) {
      pv[k] = rational();
      qv[k] = rational();
      bindings.emplace_back(pc[k], pv[k]);
      bindings.emplace_back(qc_[k], qv[k]);
    }
    Quaternion pn = Quaternion::from_components(pv[0], pv[1], pv[2], pv[3]);
    Quaternion qn = Quaternion::from_components(qv[0], qv[1], qv[2], qv[3]);
    if (qn.is_zero()) continue;
    Quaternion want = pn * qn.inverse();
    auto got = product.components();
    auto w = want.components();
    for (int k = 0; k < 4; ++k) CHECK(qc::number::substitute(got[k], bindings) == w[k]);
  }
}
