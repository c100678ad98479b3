// Unit tests of the algebra against the document: the multiplication table of 1, i, j, k, the
// pair-form product against Hamilton's component formula written out here, Example 1 (a rotation
// by π/2 about (1/√2, 0, 1/√2)) and Example 2 (a translation as a dual quaternion) at every step,
// the dual-quaternion product against the document's expanded eight-component formula, the three
// conjugates, and the errors. Expected values are written by hand from the document.
#include <catch2/catch.hpp>

#include <array>
#include <string>

#include "algebra/algebra.hpp"
#include "print/scalar.hpp"

namespace {

using qc::algebra::DualQuaternion;
using qc::algebra::Quaternion;
using qc::algebra::Vector3;
using qc::number::Context;
using qc::number::Number;
using qc::number::NumberError;
namespace algebra = qc::algebra;

struct Algebra {
  Context ctx;
  Number n(long value) { return Number::integer(ctx, value); }
  Number q(long num, long den) { return Number::rational(ctx, num, den); }
  Vector3 vec(long x, long y, long z) { return algebra::make_vector(n(x), n(y), n(z)); }
  Vector3 vec(Number x, Number y, Number z) { return algebra::make_vector(std::move(x), std::move(y), std::move(z)); }
  Quaternion quat(long w, long x, long y, long z) { return Quaternion::from_components(n(w), n(x), n(y), n(z)); }
  DualQuaternion dual(long a, Vector3 v, long a_eps, Vector3 v_eps) {
    return DualQuaternion::from_parts(n(a), std::move(v), n(a_eps), std::move(v_eps));
  }
};

std::string text(const Number& x, qc::print::Flavour flavour = qc::print::Flavour::unicode) {
  return qc::print::format_scalar(x.form(15, false), qc::print::ScalarStyle{flavour, true});
}

// Hamilton's product in components, written out independently of the pair form:
// (a1 + b1 i + c1 j + d1 k)(a2 + b2 i + c2 j + d2 k).
Quaternion hamilton(const Quaternion& p, const Quaternion& q) {
  auto [a1, b1, c1, d1] = p.components();
  auto [a2, b2, c2, d2] = q.components();
  return Quaternion::from_components(a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,  //
                                     a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,  //
                                     a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,  //
                                     a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2);
}

}  // namespace

TEST_CASE_METHOD(Algebra, "the multiplication table of 1, i, j, k", "[algebra][quaternion]") {
  const std::array<Quaternion, 4> e = {quat(1, 0, 0, 0), quat(0, 1, 0, 0), quat(0, 0, 1, 0), quat(0, 0, 0, 1)};
  const char* names[] = {"1", "i", "j", "k"};
  // table[r][c] = e[r]·e[c] as (sign, basis index), read off the document's slide 2
  struct Entry {
    int sign;
    int index;
  };
  const Entry table[4][4] = {
      {{+1, 0}, {+1, 1}, {+1, 2}, {+1, 3}},  // 1·1 = 1,  1·i = i,   1·j = j,   1·k = k
      {{+1, 1}, {-1, 0}, {+1, 3}, {-1, 2}},  // i·1 = i,  i·i = −1,  i·j = k,   i·k = −j
      {{+1, 2}, {-1, 3}, {-1, 0}, {+1, 1}},  // j·1 = j,  j·i = −k,  j·j = −1,  j·k = i
      {{+1, 3}, {+1, 2}, {-1, 1}, {-1, 0}},  // k·1 = k,  k·i = j,   k·j = −i,  k·k = −1
  };
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      INFO(names[r] << " * " << names[c]);
      const Entry& want = table[r][c];
      Quaternion expected = want.sign > 0 ? e[want.index] : -e[want.index];
      CHECK(e[r] * e[c] == expected);
    }
  }
  // and spelled out once more without the table
  Quaternion i = quat(0, 1, 0, 0), j = quat(0, 0, 1, 0), k = quat(0, 0, 0, 1);
  CHECK(i * j == k);
  CHECK(j * i == quat(0, 0, 0, -1));
  CHECK(i * j * k == quat(-1, 0, 0, 0));
  CHECK_FALSE(i * j == j * i);
}

TEST_CASE_METHOD(Algebra, "the pair-form product agrees with Hamilton's component formula", "[algebra][quaternion]") {
  const Quaternion p[] = {
      Quaternion::from_components(q(1, 2), q(-3, 4), n(2), q(5, 3)),
      Quaternion::from_components(n(3), n(-1), n(4), n(1)),
      Quaternion::from_components(q(-7, 9), n(0), q(2, 5), n(-6)),
      Quaternion::from_components(n(0), q(1, 3), q(1, 7), q(-8, 3)),
  };
  for (const auto& a : p)
    for (const auto& b : p) CHECK(a * b == hamilton(a, b));
  // one product by hand: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = −60 + 12i + 30j + 24k
  CHECK(quat(1, 2, 3, 4) * quat(5, 6, 7, 8) == quat(-60, 12, 30, 24));
  CHECK(quat(5, 6, 7, 8) * quat(1, 2, 3, 4) == quat(-60, 20, 14, 32));
}

TEST_CASE_METHOD(Algebra, "quaternion addition, norm, conjugate and inverse", "[algebra][quaternion]") {
  CHECK(quat(1, 2, 3, 4) + quat(5, 6, 7, 8) == quat(6, 8, 10, 12));
  CHECK(quat(1, 2, 3, 4) - quat(5, 6, 7, 8) == quat(-4, -4, -4, -4));
  CHECK(quat(1, 2, 3, 4).conj() == quat(1, -2, -3, -4));
  CHECK(quat(1, 2, 3, 4).norm2() == n(30));
  CHECK(quat(1, 2, 2, 4).norm() == n(5));
  CHECK(quat(1, 2, 3, 4).inverse() == Quaternion::from_components(q(1, 30), q(-1, 15), q(-1, 10), q(-2, 15)));
  CHECK(quat(1, 2, 2, 4).normalized() == Quaternion::from_components(q(1, 5), q(2, 5), q(2, 5), q(4, 5)));
  CHECK(n(2) * quat(1, 2, 3, 4) == quat(2, 4, 6, 8));
  CHECK(quat(1, 2, 3, 4) * n(2) == quat(2, 4, 6, 8));
  CHECK(quat(2, 4, 6, 8) / n(2) == quat(1, 2, 3, 4));
  CHECK(Quaternion::real(n(3)) == quat(3, 0, 0, 0));
  CHECK(Quaternion::pure(vec(1, 2, 3)) == quat(0, 1, 2, 3));
  CHECK(Quaternion::one(ctx) == quat(1, 0, 0, 0));
  CHECK(quat(0, 0, 0, 0).is_zero());
  CHECK_FALSE(quat(0, 0, 0, 1).is_zero());
  CHECK(algebra::dot(vec(1, 2, 3), vec(4, 5, 6)) == n(32));
  CHECK(algebra::equal(algebra::cross(vec(1, 2, 3), vec(4, 5, 6)), vec(-3, 6, -3)));
  CHECK(algebra::equal(algebra::cross(vec(1, 0, 0), vec(0, 1, 0)), vec(0, 0, 1)));
  CHECK(algebra::is_zero(algebra::zero_vector(ctx)));
  CHECK_FALSE(algebra::equal(vec(1, 2, 3), vec(1, 2, 4)));
}

TEST_CASE_METHOD(Algebra, "Example 1: rotating (1, 0, 0) by π/2 about (1/√2, 0, 1/√2)",
                 "[algebra][rotation][example]") {
  Number r = n(1) / sqrt(n(2));  // 1/√2
  Number half = q(1, 2);
  Number theta = Number::pi(ctx) / n(2);
  Vector3 axis = vec(r, n(0), r);
  Quaternion x = Quaternion::pure(vec(1, 0, 0));

  Quaternion rot = algebra::axis_angle(axis, theta);
  CHECK(rot == Quaternion(r, vec(half, n(0), half)));
  CHECK(rot.is_exact());
  CHECK(rot.norm2() == n(1));
  CHECK(text(rot.scalar()) == "1/√2");
  CHECK(text(rot.scalar(), qc::print::Flavour::ascii) == "1/sqrt(2)");
  CHECK(text(rot.vector()(0)) == "1/2");
  CHECK(text(rot.vector()(1)) == "0");
  CHECK(text(rot.vector()(2)) == "1/2");
  // The axis need not be a unit vector: axis_angle normalises it.
  CHECK(algebra::axis_angle(vec(1, 0, 1), theta) == rot);
  CHECK(algebra::axis_angle(vec(5, 0, 5), theta) == rot);

  Quaternion inv = rot.inverse();
  CHECK(inv == Quaternion(r, vec(-half, n(0), -half)));
  CHECK(inv == rot.conj());  // a unit quaternion's inverse is its conjugate
  CHECK(text(inv.vector()(0)) == "-1/2");

  Quaternion qx = rot * x;
  CHECK(qx == Quaternion(-half, vec(r, half, n(0))));
  CHECK(text(qx.scalar()) == "-1/2");
  CHECK(text(qx.vector()(0)) == "1/√2");
  CHECK(text(qx.vector()(1)) == "1/2");
  CHECK(text(qx.vector()(2)) == "0");

  Quaternion qxq = qx * inv;
  CHECK(qxq == Quaternion(n(0), vec(half, r, half)));
  CHECK(text(qxq.scalar()) == "0");
  CHECK(text(qxq.vector()(0)) == "1/2");
  CHECK(text(qxq.vector()(1)) == "1/√2");
  CHECK(text(qxq.vector()(2)) == "1/2");
  CHECK(text(qxq.vector()(1), qc::print::Flavour::latex) == "\\frac{1}{\\sqrt{2}}");

  CHECK(algebra::rotate(rot, x) == qxq);
  Vector3 moved = algebra::rotate(rot, vec(1, 0, 0));
  CHECK(algebra::equal(moved, vec(half, r, half)));
  CHECK(algebra::is_exact(moved));
  // R_q ignores the norm of q: 3q rotates the same way.
  CHECK(algebra::equal(algebra::rotate(n(3) * rot, vec(1, 0, 0)), vec(half, r, half)));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Algebra, "rotations about the coordinate axes", "[algebra][rotation]") {
  Number pi = Number::pi(ctx);
  // active rotation by π/2 about z turns x into y
  CHECK(algebra::equal(algebra::rotate(algebra::axis_angle(vec(0, 0, 1), pi / n(2)), vec(1, 0, 0)), vec(0, 1, 0)));
  CHECK(algebra::equal(algebra::rotate(algebra::axis_angle(vec(1, 0, 0), pi / n(2)), vec(0, 1, 0)), vec(0, 0, 1)));
  CHECK(algebra::equal(algebra::rotate(algebra::axis_angle(vec(0, 1, 0), pi / n(2)), vec(0, 0, 1)), vec(1, 0, 0)));
  CHECK(algebra::equal(algebra::rotate(algebra::axis_angle(vec(0, 0, 1), pi), vec(1, 2, 3)), vec(-1, -2, 3)));
  // by 2π/3 about (1, 1, 1) the axes cycle x → y → z
  Quaternion cycle = algebra::axis_angle(vec(1, 1, 1), n(2) * pi / n(3));
  CHECK(cycle == Quaternion::from_components(q(1, 2), q(1, 2), q(1, 2), q(1, 2)));
  CHECK(algebra::equal(algebra::rotate(cycle, vec(1, 0, 0)), vec(0, 1, 0)));
  CHECK(algebra::equal(algebra::rotate(cycle, vec(0, 1, 0)), vec(0, 0, 1)));
  // by π/6 about z: (cos π/6, sin π/6, 0)
  CHECK(algebra::equal(algebra::rotate(algebra::axis_angle(vec(0, 0, 2), pi / n(6)), vec(1, 0, 0)),
                       vec(sqrt(n(3)) / n(2), q(1, 2), n(0))));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Algebra, "Example 2: translating (3, 1, 0) by (0, 2, 4)", "[algebra][dual][example]") {
  Vector3 x = vec(3, 1, 0);
  Vector3 t = vec(0, 2, 4);
  DualQuaternion qt = DualQuaternion::translation(t);
  CHECK(qt == dual(1, vec(0, 0, 0), 0, vec(0, 1, 2)));  // (1, 0, 0, T/2)
  DualQuaternion px = DualQuaternion::point(x);
  CHECK(px == dual(1, vec(0, 0, 0), 0, vec(3, 1, 0)));  // (1, 0, 0, x)

  DualQuaternion first = qt * px;
  CHECK(first == dual(1, vec(0, 0, 0), 0, vec(3, 2, 2)));  // (1, 0, 0, x + T/2)
  CHECK(first * qt == dual(1, vec(0, 0, 0), 0, vec(3, 3, 4)));
  CHECK(qt.conj_combined() == qt);  // the combined conjugate leaves a translation as it is

  DualQuaternion f = algebra::transform(qt, px);
  CHECK(f == DualQuaternion::from_parts(n(1), vec(0, 0, 0), n(0), vec(3, 3, 4)));
  CHECK(f == DualQuaternion::point(vec(3, 3, 4)));
  auto c = f.components();
  const long want[8] = {1, 0, 0, 0, 0, 3, 3, 4};
  for (int i = 0; i < 8; ++i) CHECK(c[i] == n(want[i]));
}

TEST_CASE_METHOD(Algebra, "the dual-quaternion product agrees with the document's expanded formula",
                 "[algebra][dual]") {
  // (a, v, aε, vε)(b, u, bε, uε) =
  //   (ab − ⟨v,u⟩, a u + b v + v×u, a bε + aε b − ⟨v,uε⟩ − ⟨vε,u⟩,
  //    a uε + bε v + aε u + b vε + v×uε + vε×u), in components, with dot and cross written here.
  auto dot = [](const std::array<Number, 3>& p, const std::array<Number, 3>& s) {
    return p[0] * s[0] + p[1] * s[1] + p[2] * s[2];
  };
  auto cross = [](const std::array<Number, 3>& p, const std::array<Number, 3>& s) {
    return std::array<Number, 3>{p[1] * s[2] - p[2] * s[1], p[2] * s[0] - p[0] * s[2], p[0] * s[1] - p[1] * s[0]};
  };
  auto expanded = [&](const DualQuaternion& p, const DualQuaternion& s) {
    auto l = p.components();
    auto r = s.components();
    const Number &a = l[0], &a_e = l[4], &b = r[0], &b_e = r[4];
    std::array<Number, 3> v{l[1], l[2], l[3]}, v_e{l[5], l[6], l[7]}, u{r[1], r[2], r[3]}, u_e{r[5], r[6], r[7]};
    auto vu = cross(v, u), vue = cross(v, u_e), veu = cross(v_e, u);
    std::array<Number, 8> out;
    out[0] = a * b - dot(v, u);
    out[4] = a * b_e + a_e * b - dot(v, u_e) - dot(v_e, u);
    for (int i = 0; i < 3; ++i) {
      out[1 + i] = a * u[i] + b * v[i] + vu[i];
      out[5 + i] = a * u_e[i] + b_e * v[i] + a_e * u[i] + b * v_e[i] + vue[i] + veu[i];
    }
    return out;
  };
  const DualQuaternion p[] = {
      dual(1, vec(2, 3, 4), 5, vec(6, 7, 8)),
      dual(-2, vec(1, 0, -3), 4, vec(-1, 2, 5)),
      DualQuaternion::from_parts(q(1, 2), vec(q(1, 3), n(-2), q(3, 4)), q(-5, 6), vec(n(1), q(2, 9), n(0))),
  };
  for (const auto& l : p) {
    for (const auto& r : p) {
      auto got = (l * r).components();
      auto want = expanded(l, r);
      for (int i = 0; i < 8; ++i) {
        INFO("component " << i);
        CHECK(got[i] == want[i]);
      }
    }
  }
  // ε² = 0: (0, 0, 1, 0)·(0, 0, 1, 0) = 0
  DualQuaternion eps = dual(0, vec(0, 0, 0), 1, vec(0, 0, 0));
  CHECK(eps * eps == dual(0, vec(0, 0, 0), 0, vec(0, 0, 0)));
}

TEST_CASE_METHOD(Algebra, "the three conjugates of a dual quaternion", "[algebra][dual]") {
  DualQuaternion p = dual(1, vec(2, 3, 4), 5, vec(6, 7, 8));
  CHECK(p.conj_combined() == dual(1, vec(-2, -3, -4), -5, vec(6, 7, 8)));
  CHECK(p.conj_quaternion() == dual(1, vec(-2, -3, -4), 5, vec(-6, -7, -8)));
  CHECK(p.conj_dual() == dual(1, vec(2, 3, 4), -5, vec(-6, -7, -8)));
  // each is an involution, and the combined one is the other two together
  CHECK(p.conj_combined().conj_combined() == p);
  CHECK(p.conj_quaternion().conj_dual() == dual(1, vec(-2, -3, -4), -5, vec(6, 7, 8)));
  CHECK_FALSE(p.conj_quaternion() == p.conj_dual());
}

TEST_CASE_METHOD(Algebra, "dual-quaternion parts, sums and inverse", "[algebra][dual]") {
  DualQuaternion p = dual(1, vec(2, 3, 4), 5, vec(6, 7, 8));
  CHECK(p.real() == quat(1, 2, 3, 4));
  CHECK(p.dual() == quat(5, 6, 7, 8));
  CHECK(p + p == dual(2, vec(4, 6, 8), 10, vec(12, 14, 16)));
  CHECK(p - p == dual(0, vec(0, 0, 0), 0, vec(0, 0, 0)));
  CHECK(-p == dual(-1, vec(-2, -3, -4), -5, vec(-6, -7, -8)));
  CHECK(n(2) * p == p + p);
  CHECK(p / n(2) == DualQuaternion::from_parts(q(1, 2), vec(n(1), q(3, 2), n(2)), q(5, 2), vec(n(3), q(7, 2), n(4))));
  CHECK(DualQuaternion::rotation(quat(1, 2, 3, 4)) == dual(1, vec(2, 3, 4), 0, vec(0, 0, 0)));
  // (1 + ε(0, T/2))⁻¹ = 1 − ε(0, T/2): the inverse of a translation translates back
  DualQuaternion t = DualQuaternion::translation(vec(2, 4, 6));
  CHECK(t.inverse() == DualQuaternion::translation(vec(-2, -4, -6)));
  // (1 + ε qε)⁻¹ = 1 − ε qε
  DualQuaternion u = dual(1, vec(0, 0, 0), 5, vec(6, 7, 8));
  CHECK(u.inverse() == dual(1, vec(0, 0, 0), -5, vec(-6, -7, -8)));
  CHECK(p * p.inverse() == DualQuaternion::from_parts(n(1), vec(0, 0, 0), n(0), vec(0, 0, 0)));
}

TEST_CASE_METHOD(Algebra, "failures throw NumberError", "[algebra][errors]") {
  CHECK_THROWS_AS(quat(0, 0, 0, 0).inverse(), NumberError);
  CHECK_THROWS_AS(quat(0, 0, 0, 0).normalized(), NumberError);
  CHECK_THROWS_AS(quat(1, 2, 3, 4) / n(0), NumberError);
  CHECK_THROWS_AS(algebra::axis_angle(vec(0, 0, 0), Number::pi(ctx)), NumberError);
  CHECK_THROWS_AS(algebra::rotate(quat(0, 0, 0, 0), vec(1, 0, 0)), NumberError);
  CHECK_THROWS_AS(dual(0, vec(0, 0, 0), 1, vec(2, 3, 4)).inverse(), NumberError);
  CHECK_THROWS_AS(dual(1, vec(2, 3, 4), 5, vec(6, 7, 8)) / n(0), NumberError);
}
