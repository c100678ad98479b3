// Unit tests of the number engine's exact core: decimal literals, the four operations, integer and
// rational powers, exact comparison, and the limits that keep exact work bounded. Every expected
// value is built a different way from the value under test (a literal against Number::rational, a
// product of roots against a single root), so an assertion can only pass when the engine is right.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "number/number.hpp"
#include "numbers.hpp"

namespace {

using qc::number::Context;
using qc::number::Number;
using qc::number::NumberError;
using qc::test::Numbers;

std::string digits17(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

TEST_CASE_METHOD(Numbers, "decimal literals are exact rationals", "[number][parse]") {
  CHECK(dec("0.5") == q(1, 2));
  CHECK(dec("0.1") == q(1, 10));
  CHECK(dec(".5") == q(1, 2));
  CHECK(dec("3.25") == q(13, 4));
  CHECK(dec("1e-3") == q(1, 1000));
  CHECK(dec("2E+5") == n(200000));
  CHECK(dec("12") == n(12));
  CHECK(dec("0.125e2") == q(25, 2));
  CHECK(dec("007") == n(7));
  // 0.1 is not a binary fraction: an exact literal must not be a rounded double.
  CHECK(dec("0.1") * n(10) == n(1));
  CHECK(dec("0.1") + dec("0.2") == dec("0.3"));
  CHECK(dec("0.1").is_exact());
  CHECK(dec("0.1").is_rational());
  CHECK_FALSE(dec("0.1") == q(1, 9));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "malformed decimal literals throw NumberError", "[number][parse]") {
  CHECK_THROWS_AS(dec("1.2.3"), NumberError);
  CHECK_THROWS_AS(dec("e5"), NumberError);
  CHECK_THROWS_AS(dec(""), NumberError);
  CHECK_THROWS_AS(dec("."), NumberError);
  CHECK_THROWS_AS(dec("1e"), NumberError);
  CHECK_THROWS_AS(dec("1e+"), NumberError);
  CHECK_THROWS_AS(dec("1x"), NumberError);
  CHECK_THROWS_AS(dec(" 1"), NumberError);
}

TEST_CASE_METHOD(Numbers, "a literal too large to hold exactly throws, unless it is zero", "[number][parse][limits]") {
  CHECK_THROWS_AS(dec("1e999999"), NumberError);
  CHECK_THROWS_AS(dec("1e-999999"), NumberError);
  Number zero = dec("0e999999");
  CHECK(zero.is_exact());
  CHECK(zero.is_zero());
  CHECK(zero == n(0));
  CHECK(dec("0.000e999999") == n(0));
  // Within the limits: 10^1000 built by literal and by power agree.
  CHECK(dec("1e1000") == pow(n(10), 1000L));
}

TEST_CASE_METHOD(Numbers, "the four operations on rationals", "[number][arith]") {
  CHECK(q(1, 2) + q(1, 3) == q(5, 6));
  CHECK(q(1, 2) - q(1, 3) == q(1, 6));
  CHECK(q(2, 3) * q(9, 4) == q(3, 2));
  CHECK(q(3, 4) / q(3, 8) == n(2));
  CHECK(-q(1, 2) == q(-1, 2));
  CHECK(q(2, -4) == q(-1, 2));
  CHECK(n(7) - n(7) == n(0));
  CHECK((n(7) - n(7)).is_zero());
  CHECK(q(6, 6).is_one());
  Number x = q(1, 2);
  x += q(1, 4);
  CHECK(x == q(3, 4));
  x *= n(4);
  CHECK(x == n(3));
  x /= n(6);
  CHECK(x == q(1, 2));
  x -= n(1);
  CHECK(x == q(-1, 2));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "division by zero throws NumberError", "[number][arith]") {
  CHECK_THROWS_AS(n(1) / n(0), NumberError);
  CHECK_THROWS_AS(q(1, 0), NumberError);
  CHECK_THROWS_AS(sqrt(n(2)) / (sqrt(n(2)) - sqrt(n(2))), NumberError);
  CHECK_THROWS_AS(n(1) / Number::approximate(ctx, 0.0), NumberError);
}

TEST_CASE_METHOD(Numbers, "integer and rational powers", "[number][pow]") {
  CHECK(pow(n(2), 10L) == n(1024));
  CHECK(pow(n(2), n(10)) == n(1024));
  CHECK(pow(q(1, 2), -3L) == n(8));
  CHECK(pow(q(1, 2), n(-3)) == n(8));
  CHECK(pow(n(-2), 3L) == n(-8));
  CHECK(pow(q(2, 3), 0L) == n(1));
  CHECK(pow(n(0), n(0)) == n(1));
  CHECK(pow(n(3), 40L) == dec("12157665459056928801"));
  CHECK(pow(n(4), q(3, 2)) == n(8));
  CHECK(pow(n(8), q(1, 3)) == n(2));
  CHECK(pow(n(-8), q(1, 3)) == n(-2));
  CHECK(pow(n(-8), q(2, 3)) == n(4));
  CHECK(pow(n(4), q(-1, 2)) == q(1, 2));
  CHECK(pow(n(2), q(1, 2)) == sqrt(n(2)));
  CHECK(pow(n(2), q(1, 2)).is_exact());
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "powers that have no exact real value throw NumberError", "[number][pow]") {
  CHECK_THROWS_AS(pow(n(0), -1L), NumberError);
  CHECK_THROWS_AS(pow(n(0), n(-1)), NumberError);
  CHECK_THROWS_AS(pow(n(0), q(-1, 2)), NumberError);
  CHECK_THROWS_AS(pow(n(-4), q(1, 2)), NumberError);
}

TEST_CASE_METHOD(Numbers, "a power past the limits throws before computing", "[number][pow][limits]") {
  // without the limits these would compute for minutes or exhaust memory: the test's timeout, not
  // a clock read here, catches that
  CHECK_THROWS_AS(pow(n(2), 100001L), NumberError);
  CHECK_THROWS_AS(pow(n(2), n(100001)), NumberError);
  CHECK_THROWS_AS(pow(q(1, 2), -100001L), NumberError);
  CHECK_THROWS_AS(pow(n(10), 50000L), NumberError);           // about 50,000 digits
  CHECK_THROWS_AS(pow(n(2), dec("1e30")), NumberError);       // an exponent past a long
  CHECK_THROWS_AS(pow(n(2), q(1, 100001)), NumberError);      // a root of too high an index
}

TEST_CASE_METHOD(Numbers, "exact equality of radicals", "[number][compare]") {
  CHECK(sqrt(n(2)) * sqrt(n(2)) == n(2));
  CHECK(sqrt(n(8)) == n(2) * sqrt(n(2)));
  CHECK(pow(sqrt(n(2)) + sqrt(n(3)), 2L) == n(5) + n(2) * sqrt(n(6)));
  CHECK(sqrt(n(2)) * sqrt(n(3)) == sqrt(n(6)));
  CHECK(n(1) / sqrt(n(2)) == sqrt(n(2)) / n(2));
  CHECK(sqrt(q(1, 4)) == q(1, 2));
  CHECK(sqrt(n(12)) == n(2) * sqrt(n(3)));
  CHECK_FALSE(sqrt(n(2)) == dec("1.4142135623730951"));
  CHECK_FALSE(sqrt(n(2)).is_rational());
  CHECK(sqrt(n(2)).is_exact());
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "exact ordering", "[number][compare]") {
  CHECK(compare(sqrt(n(2)), dec("1.4142")) > 0);
  CHECK(compare(sqrt(n(2)), dec("1.41422")) < 0);
  CHECK(compare(dec("1.4142"), sqrt(n(2))) < 0);
  CHECK(compare(q(1, 3), q(1, 3)) == 0);
  CHECK(compare(q(1, 3), q(1, 2)) < 0);
  CHECK(compare(pi(), q(22, 7)) < 0);
  CHECK(compare(pi(), q(333, 106)) > 0);
  CHECK(compare(pi(), q(355, 113)) < 0);
  CHECK(compare(sqrt(n(2)) + sqrt(n(3)), pi()) > 0);  // 3.1462… > 3.1415…
  CHECK(sqrt(n(3)).sign() == 1);
  CHECK((n(1) - sqrt(n(2))).sign() == -1);
  CHECK((sqrt(n(2)) * sqrt(n(2)) - n(2)).sign() == 0);
  CHECK(abs(n(1) - sqrt(n(2))) == sqrt(n(2)) - n(1));
  CHECK(ctx.events.pending().empty());
}

TEST_CASE_METHOD(Numbers, "square roots", "[number][sqrt]") {
  CHECK(sqrt(n(0)) == n(0));
  CHECK(sqrt(n(49)) == n(7));
  CHECK(sqrt(q(9, 16)) == q(3, 4));
  CHECK(sqrt(n(49)).is_rational());
  CHECK_THROWS_AS(sqrt(n(-1)), NumberError);
  CHECK_THROWS_AS(sqrt(q(-1, 4)), NumberError);
  CHECK_THROWS_AS(sqrt(n(1) - sqrt(n(2))), NumberError);
  CHECK_THROWS_AS(sqrt(Number::approximate(ctx, -0.25)), NumberError);
}

TEST_CASE_METHOD(Numbers, "integer and rational read-back", "[number][convert]") {
  long out = 0;
  CHECK(n(1024).to_long(out));
  CHECK(out == 1024);
  CHECK(pow(n(2), 62L).to_long(out));
  CHECK(out == 4611686018427387904L);
  CHECK_FALSE(pow(n(2), 64L).to_long(out));
  CHECK_FALSE(q(1, 2).to_long(out));
  CHECK_FALSE(sqrt(n(2)).to_long(out));
  CHECK(q(1, 2).is_rational());
  CHECK(n(-3).is_rational());
  CHECK_FALSE(pi().is_rational());
  CHECK(q(-3, 4).to_double() == -0.75);
  CHECK(n(1).one() == n(1));
  CHECK(n(5).zero() == n(0));
}

TEST_CASE_METHOD(Numbers, "decimal text of exact numbers", "[number][decimal]") {
  CHECK(q(1, 3).decimal(15) == "0.333333333333333");
  CHECK(q(2, 3).decimal(15) == "0.666666666666667");
  CHECK(q(-1, 3).decimal(15) == "-0.333333333333333");
  CHECK(q(1, 2).decimal(15) == "0.5");
  CHECK(n(0).decimal(15) == "0");
  CHECK(pi().decimal(15) == "3.14159265358979");
  CHECK(sqrt(n(2)).decimal(5) == "1.4142");
  CHECK(dec("1e20").decimal(15) == "1e20");
  CHECK(dec("1e-30").decimal(15) == "1e-30");
}

TEST_CASE("copies, moves and assignment keep the value", "[number][lifetime]") {
  Context ctx;
  Number a = sqrt(Number::integer(ctx, 2));
  Number b(a);
  CHECK(b * b == Number::integer(ctx, 2));
  Number c(std::move(b));
  CHECK(c * c == Number::integer(ctx, 2));
  Number d = Number::approximate(ctx, 0.25);
  d = a;  // approximate ← exact
  CHECK(d.is_exact());
  CHECK(d * d == Number::integer(ctx, 2));
  a = Number::approximate(ctx, 0.25);  // exact ← approximate
  CHECK_FALSE(a.is_exact());
  CHECK(a.to_double() == 0.25);
  Number e;
  CHECK(e.empty());
  e = c;
  CHECK_FALSE(e.empty());
  CHECK(e == c);
  CHECK_THROWS_AS(Number().context(), std::logic_error);
}

// ---- regressions: defects found while these tests were written, since fixed in src/number ----

// parse_decimal bounded the digit count and the exponent separately, so a literal whose digits and
// exponent together pass the limit was accepted. 20,000 nines times 10^20,000 is an integer of
// 40,000 digits (about 133,000 bits); Limits::max_bits allows 100,000 bits (about 30,000 digits).
TEST_CASE_METHOD(Numbers, "regression: a literal whose digits and exponent together pass the limit throws",
                 "[number][parse][limits][regression]") {
  std::string literal = std::string(20000, '9') + "e20000";
  CHECK_THROWS_AS(dec(literal), NumberError);
  CHECK(dec(std::string(9000, '9') + "e9000") == pow(n(10), 18000L) - pow(n(10), 9000L));  // within
}

// pow(x, n) guessed the size of a rational power as (bits(x) − 1)·|n| and left the rest to
// check_size; but Calcium kept a large power of an integer as a symbolic power, not a rational,
// and check_size measures only rationals. 3^99999 has about 158,500 bits; 2^100000 has 100,001.
TEST_CASE_METHOD(Numbers, "regression: an integer power past the size limit throws",
                 "[number][pow][limits][regression]") {
  CHECK_THROWS_AS(pow(n(3), 99999L), NumberError);
  CHECK_THROWS_AS(pow(n(2), 100000L), NumberError);
  CHECK_THROWS_AS(pow(q(1, 3), -99999L), NumberError);
}

// The same symbolic power made is_rational() false for an integer within the limits.
TEST_CASE_METHOD(Numbers, "regression: a large integer power is still rational", "[number][pow][regression]") {
  Number big = pow(n(3), 50000L);  // about 79,000 bits: within the limit
  CHECK(big == pow(n(3), 25000L) * pow(n(3), 25000L));
  CHECK(big.is_rational());
}

// pow(x, long n) computed std::labs(n), which overflows for n = LONG_MIN (UBSan: "negation of
// -9223372036854775808 cannot be represented in type 'long int'"); without the sanitizer the limit
// check passed and an exact 2^-9223372036854775808 came back. The exponent reaches pow(x, long)
// through pow(x, y) with an exact integer y that fits a long.
TEST_CASE_METHOD(Numbers, "regression: the exponent LONG_MIN is past the limit", "[number][pow][limits][regression]") {
  CHECK_THROWS_AS(pow(n(2), -dec("9223372036854775807")), NumberError);
  CHECK_THROWS_AS(pow(n(2), -dec("9223372036854775808")), NumberError);
  CHECK_THROWS_AS(pow(sqrt(n(2)), -dec("9223372036854775808")), NumberError);
}

// Number::to_double used fmpq_get_d, which rounds toward zero, for exact rationals; the header
// promises the nearest double. 1/10 came back as 0.09999999999999999167 (the double below 0.1).
TEST_CASE_METHOD(Numbers, "regression: to_double of an exact rational is the nearest double",
                 "[number][convert][regression]") {
  // 17 significant digits tell neighbouring doubles apart; the right sides are what strtod gives.
  CHECK(digits17(dec("0.1").to_double()) == "0.10000000000000001");
  CHECK(digits17(dec("1.1").to_double()) == "1.1000000000000001");
  CHECK(digits17(dec("123.456").to_double()) == "123.456");
  CHECK(digits17(q(1, 10).to_approximate().to_double()) == "0.10000000000000001");
  CHECK(digits17(dec("0.3").to_double()) == "0.29999999999999999");  // the nearest is below here
}

TEST_CASE_METHOD(Numbers, "a number without a context takes the context of the number it meets", "[number][free]") {
  // Eigen's Scalar(0) and Scalar(1)
  Number zero(0), one(1), two(2);
  CHECK(zero.is_exact());
  CHECK(zero.is_zero());
  CHECK(one.is_one());
  CHECK_FALSE(one.empty());
  CHECK(Number().empty());
  // free with free stays free while it is an integer
  Number six = two * Number(3);
  long v = 0;
  REQUIRE(six.to_long(v));
  CHECK(v == 6);
  CHECK((-six).sign() == -1);
  CHECK(compare(two, Number(3)) < 0);
  // free with an exact or a ball: the result is that number's kind, in its context
  Number third = one / q(3, 1);
  CHECK(&third.context() == &ctx);
  CHECK(third == q(1, 3));
  CHECK(q(1, 2) + one == q(3, 2));
  CHECK((zero * Number::approximate(ctx, 2.5)).is_exact());  // 0·x is exactly 0
  Number ball = Number::approximate(ctx, 2.5) - two;
  CHECK_FALSE(ball.is_exact());
  CHECK(ball.to_double() == 0.5);
  CHECK(compare(two, q(5, 2)) < 0);
  CHECK(compare(q(5, 2), two) > 0);
  // what needs a context of its own is a logic error, never a wrong value
  CHECK_THROWS_AS(two.context(), std::logic_error);
  CHECK_THROWS_AS(one / Number(3), std::logic_error);
  CHECK_THROWS_AS(Number(1L << 62) * Number(4), std::logic_error);
  CHECK_THROWS_AS(one / zero, NumberError);
}
