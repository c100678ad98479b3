// Unit tests of the elementary functions: exact sin, cos, tan at rational multiples of π (checked
// against closed forms built from sqrt), the inverse functions recognising rational multiples of π,
// and the approximate path (transcendental results, approximate operands), whose doubles are
// checked against values computed independently (to 16 digits) outside quatcalc.
#include <catch2/catch.hpp>

#include <cmath>

#include "number/number.hpp"
#include "numbers.hpp"

namespace {

using qc::number::Context;
using qc::number::Number;
using qc::number::NumberError;
using qc::test::Numbers;

// |x − expected| ≤ tolerance, as a double
bool near(const Number& x, double expected, double tolerance) {
  return std::abs(x.to_double() - expected) <= tolerance;
}

}  // namespace

TEST_CASE_METHOD(Numbers, "cos and sin at the document's angles are exact", "[number][trig]") {
  Number c4 = cos(pi() / n(4));
  CHECK(c4 == sqrt(n(2)) / n(2));
  CHECK(c4.is_exact());
  Number s6 = sin(pi() / n(6));
  CHECK(s6 == q(1, 2));
  CHECK(s6.is_exact());
  CHECK(s6.is_rational());
  Number c8 = cos(pi() / n(8));
  CHECK(c8 == sqrt(n(2) + sqrt(n(2))) / n(2));
  CHECK(c8.is_exact());
  Number c5 = cos(pi() / n(5));
  CHECK(c5 == (n(1) + sqrt(n(5))) / n(4));
  CHECK(c5.is_exact());
  Number c12 = cos(pi() / n(12));
  CHECK(c12 == (sqrt(n(6)) + sqrt(n(2))) / n(4));
  CHECK(c12.is_exact());
  CHECK(sin(pi() / n(4)) == n(1) / sqrt(n(2)));
  CHECK(cos(pi() / n(6)) == sqrt(n(3)) / n(2));
  CHECK(cos(pi() / n(3)) == q(1, 2));
  CHECK(sin(pi() / n(10)) == (sqrt(n(5)) - n(1)) / n(4));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "cos and sin reduce the angle and keep signs", "[number][trig]") {
  CHECK(cos(n(0)) == n(1));
  CHECK(sin(n(0)) == n(0));
  CHECK(sin(pi()) == n(0));
  CHECK(cos(pi()) == n(-1));
  CHECK(sin(pi_times(3, 2)) == n(-1));
  CHECK(cos(pi_times(7, 4)) == sqrt(n(2)) / n(2));
  CHECK(sin(pi_times(7, 4)) == -sqrt(n(2)) / n(2));
  CHECK(cos(-pi() / n(3)) == q(1, 2));
  CHECK(sin(-pi() / n(6)) == q(-1, 2));
  CHECK(cos(pi_times(2, 3)) == q(-1, 2));
  CHECK(cos(pi_times(1000001, 1)) == n(-1));  // reduced modulo 2π before qqbar sees it
  CHECK(sin(pi_times(1000001, 6)) == q(1, 2));  // 1000001π/6 ≡ 5π/6 (mod 2π)
  CHECK(cos(pi_times(1000001, 6)) == -sqrt(n(3)) / n(2));
  CHECK(cos(pi_times(1000001, 1)).is_exact());
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "tan is exact and undefined at odd multiples of π/2", "[number][trig]") {
  Number t3 = tan(pi() / n(3));
  CHECK(t3 == sqrt(n(3)));
  CHECK(t3.is_exact());
  CHECK(tan(pi() / n(4)) == n(1));
  CHECK(tan(pi() / n(6)) == n(1) / sqrt(n(3)));
  CHECK(tan(pi() / n(8)) == sqrt(n(2)) - n(1));
  CHECK(tan(pi() / n(12)) == n(2) - sqrt(n(3)));
  CHECK(tan(pi_times(3, 4)) == n(-1));
  CHECK(tan(n(0)) == n(0));
  CHECK_THROWS_AS(tan(pi() / n(2)), NumberError);
  CHECK_THROWS_AS(tan(pi_times(3, 2)), NumberError);
  CHECK_THROWS_AS(tan(pi_times(-1, 2)), NumberError);
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "trig past the budget is a ball; :exact strict computes it exactly",
                 "[number][trig][limits]") {
  // cos(π/N) has degree φ(2N)/2: 32 for N = 120, within the budget; 48 for N = 144, past it
  CHECK(ctx.limits.max_degree == 32);
  Number inside = cos(pi() / n(120));
  CHECK(inside.is_exact());
  CHECK(near(inside, 0.99965732497555726, 1e-15));
  Number past = cos(pi() / n(144));
  CHECK_FALSE(past.is_exact());
  CHECK(near(past, 0.9997620270799091, 1e-15));
  Number rounded = cos(pi() / n(360));  // degree 96
  CHECK_FALSE(rounded.is_exact());
  CHECK(near(rounded, 0.9999619230641713, 1e-15));
  ctx.limits.strict = true;
  Number exact = cos(pi() / n(360));  // the largest denominator computed exactly under :exact strict
  CHECK(exact.is_exact());
  CHECK(near(exact, 0.9999619230641713, 1e-15));
  CHECK_FALSE(cos(pi() / n(361)).is_exact());
  CHECK(near(cos(pi() / n(361)), 0.9999621337232169, 1e-15));
}

TEST_CASE_METHOD(Numbers, "inverse trig recognises rational multiples of π", "[number][trig][inverse]") {
  Number a = acos(q(1, 2));
  CHECK(a == pi() / n(3));
  CHECK(a.is_exact());
  CHECK(asin(sqrt(n(2)) / n(2)) == pi() / n(4));
  CHECK(atan(n(1)) == pi() / n(4));
  CHECK(atan(sqrt(n(3))) == pi() / n(3));
  CHECK(asin(q(-1, 2)) == -pi() / n(6));
  CHECK(acos(n(-1)) == pi());
  CHECK(acos(n(0)) == pi() / n(2));
  CHECK(asin(n(1)) == pi() / n(2));
  CHECK(atan(n(0)) == n(0));
  CHECK(atan(n(2) - sqrt(n(3))) == pi() / n(12));
  CHECK(acos((n(1) + sqrt(n(5))) / n(4)) == pi() / n(5));
  CHECK(asin(sqrt(n(2)) / n(2)).is_exact());
  CHECK(atan(sqrt(n(3))).is_exact());
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "atan2 picks the quadrant", "[number][trig][inverse]") {
  CHECK(atan2(n(1), n(-1)) == pi_times(3, 4));
  CHECK(atan2(n(-1), n(-1)) == pi_times(-3, 4));
  CHECK(atan2(n(0), n(-1)) == pi());
  CHECK(atan2(n(1), n(0)) == pi() / n(2));
  CHECK(atan2(n(-1), n(0)) == -pi() / n(2));
  CHECK(atan2(n(1), n(1)) == pi() / n(4));
  CHECK(atan2(n(-1), n(1)) == -pi() / n(4));
  CHECK(atan2(sqrt(n(3)), n(-1)) == pi_times(2, 3));
  CHECK(atan2(n(0), n(0)) == n(0));
  CHECK(atan2(n(1), n(-1)).is_exact());
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "inverse trig outside its domain throws NumberError", "[number][trig][inverse]") {
  CHECK_THROWS_AS(asin(n(2)), NumberError);
  CHECK_THROWS_AS(asin(q(-3, 2)), NumberError);
  CHECK_THROWS_AS(acos(q(-3, 2)), NumberError);
  CHECK_THROWS_AS(acos(sqrt(n(2))), NumberError);
  CHECK_THROWS_AS(asin(Number::approximate(ctx, 1.5)), NumberError);
}

TEST_CASE_METHOD(Numbers, "transcendental results are approximate and correctly rounded", "[number][approx]") {
  Number c1 = cos(n(1));
  CHECK_FALSE(c1.is_exact());
  CHECK(near(c1, 0.5403023058681398, 1e-15));
  Number s1 = sin(n(1));
  CHECK_FALSE(s1.is_exact());
  CHECK(near(s1, 0.8414709848078965, 1e-15));
  Number p = pow(n(2), sqrt(n(2)));
  CHECK_FALSE(p.is_exact());
  CHECK(near(p, 2.665144142690225, 1e-15));
  Number a = acos(q(1, 3));
  CHECK_FALSE(a.is_exact());
  CHECK(near(a, 1.2309594173407747, 1e-15));
  CHECK(near(atan(n(2)), 1.1071487177940904, 1e-15));
  CHECK(near(sqrt(n(2)), 1.4142135623730951, 0.0));
  CHECK(near(pi(), 3.141592653589793, 0.0));
}

TEST_CASE_METHOD(Numbers, "an approximate operand makes the result approximate", "[number][approx]") {
  Number half = Number::approximate(ctx, 0.5);
  CHECK_FALSE(half.is_exact());
  Number sum = half + q(1, 2);
  CHECK_FALSE(sum.is_exact());
  CHECK(sum.to_double() == 1.0);
  CHECK_FALSE((q(1, 2) + half).is_exact());
  CHECK_FALSE((half * sqrt(n(2))).is_exact());
  CHECK(near(half * sqrt(n(2)), 0.7071067811865476, 1e-16));
  CHECK_FALSE((n(3) / half).is_exact());
  CHECK((n(3) / half).to_double() == 6.0);
  CHECK_FALSE((-half).is_exact());
  CHECK((-half).to_double() == -0.5);
  CHECK_FALSE(sqrt(half).is_exact());
  CHECK_FALSE(cos(half).is_exact());
  CHECK(near(cos(half), 0.8775825618903728, 1e-16));
  CHECK_FALSE(pow(half, 2L).is_exact());
  CHECK(pow(half, 2L).to_double() == 0.25);
  CHECK_FALSE(atan2(half, n(1)).is_exact());
  CHECK(compare(half, q(1, 2)) == 0);
  CHECK(compare(half, q(1, 3)) > 0);
  CHECK(half.sign() == 1);
  CHECK(Number::approximate(ctx, -0.0).sign() == 0);
  Number third = q(1, 3).to_approximate();
  CHECK_FALSE(third.is_exact());
  CHECK(third.to_double() == 1.0 / 3.0);
  CHECK_THROWS_AS(Number::approximate(ctx, std::nan("")), NumberError);
  CHECK_THROWS_AS(Number::approximate(ctx, HUGE_VAL), NumberError);
  CHECK(ctx.events.pending().empty());
}

// ---- regressions: defects found while these tests were written, since fixed in src/number ----

// pow(x, y) with an approximate exponent never tried an integer exponent: to_long() is false for
// approximate numbers, so a negative base fell through to "a negative number to an irrational
// power has no real value", and in approximate mode (-2)^2 failed. Expected ≈4, approximate.
TEST_CASE_METHOD(Numbers, "regression: a negative base to an approximate integer power",
                 "[number][pow][approx][regression]") {
  Number base = Number::approximate(ctx, -2.0);
  Number two = Number::approximate(ctx, 2.0);
  REQUIRE_NOTHROW(pow(base, two));
  CHECK(pow(base, two).to_double() == 4.0);
  CHECK_FALSE(pow(base, two).is_exact());
  CHECK(pow(base, Number::approximate(ctx, 3.0)).to_double() == -8.0);
  REQUIRE_NOTHROW(pow(n(-2), two));
  CHECK(pow(n(-2), two).to_double() == 4.0);
  CHECK_THROWS_AS(pow(base, Number::approximate(ctx, 0.5)), NumberError);  // still no real value
}

// cos and sin took the exact qqbar path only when p of pπ/q fitted in a long; otherwise they fell
// back to a 128-bit ball around pπ, whose absolute error at 10^50·π (~10^11) swallowed the answer,
// and the ball's midpoint came back as if it were a rounded value: approximate 0 for both below.
TEST_CASE_METHOD(Numbers, "regression: cos and sin of a huge rational multiple of π", "[number][trig][regression]") {
  Number angle = dec("1e50") * pi();
  Number c = cos(angle);
  CHECK(near(c, 1.0, 1e-15));
  CHECK(c.is_exact());
  Number s = sin(angle + pi() / n(6));
  CHECK(near(s, 0.5, 1e-15));
}

TEST_CASE_METHOD(Numbers, "tan of a high-degree angle is a ball, and exact only under :exact strict",
                 "[number][trig][regression]") {
  // tan(π/359) by sin/cos divided in a field of degree ~179 took about 10 s. Past the budget it
  // is a ball; under :exact strict it is exact, in Q(cos(π/718)) (about a second). The value
  // agrees with the double tan(π/359).
  Number b = tan(pi() / n(359));
  CHECK_FALSE(b.is_exact());
  CHECK(std::abs(b.to_double() - std::tan(3.14159265358979323846 / 359)) < 1e-15);
  ctx.limits.strict = true;
  Number t = tan(pi() / n(359));
  CHECK(t.is_exact());
  CHECK(std::abs(t.to_double() - std::tan(3.14159265358979323846 / 359)) < 1e-15);
  CHECK(tan(pi() * q(3, 4)) == n(-1));
  CHECK_THROWS_AS(tan(pi() * q(3, 2)), NumberError);
}
