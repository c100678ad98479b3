// Balls and the budget: approximate numbers print only digits they guarantee (checked against
// exact values and against 60-digit references computed independently with mpmath at 1200
// digits), the working precision follows the digits, exact work switches to balls past the
// budget on both sides of the documented points, and a ball never turns exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "number/number.hpp"
#include "numbers.hpp"

using namespace qc::test;

namespace {

// |printed − x| ≤ one unit in the printed decimal's last place, decided exactly: the decimal is
// read back as an exact rational and x is exact.
Number read_decimal(Context& ctx, const std::string& text) {
  if (!text.empty() && text[0] == '-') return -Number::parse_decimal(ctx, text.substr(1));
  return Number::parse_decimal(ctx, text);
}

bool within_last_place(Context& ctx, const std::string& printed, const Number& x) {
  Number shown = read_decimal(ctx, printed);
  std::string mantissa = printed, exponent = "0";
  if (auto e = printed.find('e'); e != std::string::npos) {
    mantissa = printed.substr(0, e);
    exponent = printed.substr(e + 1);
  }
  // the place of the last printed digit: 10^(exponent − digits after the point)
  long after_point = 0;
  if (auto dot = mantissa.find('.'); dot != std::string::npos)
    after_point = static_cast<long>(mantissa.size() - dot - 1);
  else  // a whole number written out below a million: "40" of one digit is 4·10¹
    while (after_point > -static_cast<long>(mantissa.size()) + 1 &&
           mantissa[mantissa.size() - 1 + static_cast<std::size_t>(after_point)] == '0')
      --after_point;
  long place = std::stol(exponent) - after_point;
  Number ulp = pow(Number::integer(ctx, 10), place);
  return compare(abs(shown - x), ulp) <= 0;
}

std::string strip_sign(std::string s) { return !s.empty() && s[0] == '-' ? s.substr(1) : s; }

// The significant digits of a decimal numeral: "0.00123" has 3, "1.5e20" has 2, "40" (a whole
// number without a point: its trailing zeros hold places) has 1.
int significant(const std::string& numeral) {
  std::string m = strip_sign(numeral.substr(0, numeral.find('e')));
  if (m.find('.') == std::string::npos)
    while (m.size() > 1 && m.back() == '0') m.pop_back();
  int count = 0;
  bool started = false;
  for (char c : m) {
    if (c < '0' || c > '9') continue;
    if (c != '0') started = true;
    if (started) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE_METHOD(Numbers, "a ball prints only correct digits, at every precision", "[number][ball]") {
  // exact values and the same values computed in balls from ball operands
  struct Case {
    const char* name;
    Number exact;
    Number ball;
  };
  for (int digits : {1, 2, 3, 5, 8, 15, 20, 30, 50, 100}) {
    ctx.set_digits(digits);
    Number s2 = sqrt(n(2)), s3 = sqrt(n(3));
    Number b2 = s2.to_approximate(), b3 = s3.to_approximate(), bpi = pi().to_approximate();
    Case cases[] = {
        {"√2", s2, b2},
        {"√2·√3 + π", s2 * s3 + pi(), b2 * b3 + bpi},
        {"1/(√3 − √2)", n(1) / (s3 - s2), n(1) / (b3 - b2)},
        {"π^5/7", pow(pi(), 5) / n(7), pow(bpi, 5) / n(7)},
        {"−10^20·√2", -pow(n(10), 20) * s2, -pow(n(10), 20) * b2},
        {"√2/10^30", s2 / pow(n(10), 30), b2 / pow(n(10), 30)},
        {"cos(π/7)", cos(pi() / n(7)), cos(bpi / n(7))},
        {"sin(2π/9)", sin(pi() * q(2, 9)), sin(bpi * q(2, 9))},
    };
    for (const Case& c : cases) {
      std::string printed = c.ball.decimal(digits);
      INFO(c.name << " at " << digits << " digits: " << printed);
      CHECK_FALSE(c.ball.is_exact());
      CHECK(within_last_place(ctx, printed, c.exact));
      // no cancellation here: every asked-for digit is certain
      CHECK(significant(printed) <= digits);
      CHECK(significant(printed) >= digits - 1);
    }
  }
}

TEST_CASE_METHOD(Numbers, "cancellation leaves fewer digits, never a wrong one", "[number][ball]") {
  ctx.set_digits(15);
  Number b2 = sqrt(n(2)).to_approximate();
  // (√2 + 10^-12) − √2 keeps about 15 − 12 digits of 10^-12
  Number d = (b2 + pow(n(10), -12)) - b2;
  std::string printed = d.decimal(15);
  INFO(printed);
  CHECK(within_last_place(ctx, printed, pow(n(10), -12)));
  CHECK(significant(printed) < 15);
  // √2·√2 − 2 in balls is a ball around 0: no digit of it is certain
  Number z = b2 * b2 - n(2);
  CHECK(z.is_zero());
  CHECK(z.decimal(15) == "0");
}

TEST_CASE_METHOD(Numbers, "every elementary function gives 50 correct digits", "[number][ball]") {
  ctx.set_digits(50);
  // references: mpmath 1.3 at 1200 digits, 60 digits shown
  struct Case {
    const char* name;
    Number value;
    const char* reference;
  } cases[] = {
      {"cos(1)", cos(n(1)), "0.540302305868139717400936607442976603732310420617922227670097"},
      {"sin(1)", sin(n(1)), "0.841470984807896506652502321630298999622563060798371065672752"},
      {"tan(1)", tan(n(1)), "1.55740772465490223050697480745836017308725077238152003838395"},
      {"exp(1)", exp(n(1)), "2.71828182845904523536028747135266249775724709369995957496697"},
      {"log(2)", log(n(2)), "0.69314718055994530941723212145817656807550013436025525412068"},
      {"atan(1/3)", atan(q(1, 3)), "0.321750554396642193401404614358661319020755295557656191432803"},
      {"acos(1/3)", acos(q(1, 3)), "1.23095941734077468213492917824798737571034000935509483905555"},
      {"asin(1/3)", asin(q(1, 3)), "0.339836909454121937096392513391764066388244690332458071431924"},
      {"2^√2", pow(n(2), sqrt(n(2))), "2.66514414269022518865029724987313984827421131371465949283598"},
      {"√2 of a ball", sqrt(n(2).to_approximate()), "1.41421356237309504880168872420969807856967187537694807317668"},
      {"sin(10^100)", sin(pow(n(10), 100)), "-0.372376123661276688262086695553164295719667883567434702364415"},
      {"cos(10^1000)", cos(pow(n(10), 1000)), "-0.757047537531497939601285654564174989851828265288668472483415"},
      {"sin(√2·10^60)", sin(sqrt(n(2)) * pow(n(10), 60)),
       "0.738327856230218898314897375017664207383371815209290735767892"},
  };
  for (const Case& c : cases) {
    std::string printed = c.value.decimal(50);
    INFO(c.name << ": " << printed);
    CHECK_FALSE(c.value.is_exact());
    // the printed digits agree with the reference to within one unit in the last place, and
    // that place is the 50th significant digit (trailing zeros are not printed: e's 48th to
    // 50th are 000)
    Number ref = read_decimal(ctx, c.reference);
    CHECK(within_last_place(ctx, printed, ref));  // ref's own error is below 1e-40
    Number relative = abs(read_decimal(ctx, printed) - ref) / abs(ref);
    CHECK(compare(relative, pow(n(10), -49)) <= 0);
  }
}

TEST_CASE_METHOD(Numbers, "the budget's switch points, both sides", "[number][budget]") {
  REQUIRE(ctx.limits.max_degree == 32);
  // Q(cos(π/N)) of degree φ(2N)/2: N = 120 gives 32 (3° rotations), N = 144 gives 48
  CHECK(cos(pi_times(1, 120)).is_exact());
  CHECK_FALSE(cos(pi_times(1, 144)).is_exact());
  // 15° and 18° rotations meet in Q(cos(π/120)), degree 32: exact, and cos² + sin² is 1 exactly
  Number c24 = cos(pi_times(1, 24)), s20 = sin(pi_times(1, 20));
  Number mixed = c24 * s20;
  CHECK(mixed.is_exact());
  Number c = cos(pi_times(7, 120));
  Number s = sin(pi_times(7, 120));
  CHECK((c * c + s * s).is_one());
  CHECK((c * c + s * s).is_rational());
  // with 22.5° as well, lcm(24, 20, 16) = 240 gives degree 64: a ball, of the right value
  Number past = mixed * cos(pi_times(1, 16));
  CHECK_FALSE(past.is_exact());
  CHECK(std::fabs(past.to_double() - std::cos(M_PI / 24) * std::sin(M_PI / 20) * std::cos(M_PI / 16)) < 1e-15);
  // a square root beside a field of trigonometry: degrees multiply; 2·8 = 16 stays exact, 2·24 not
  CHECK((sqrt(n(5)) * cos(pi_times(1, 24))).is_exact());
  CHECK_FALSE((sqrt(n(5)) * cos(pi_times(1, 72))).is_exact());
  // :exact strict lifts it
  ctx.limits.strict = true;
  CHECK((mixed * cos(pi_times(1, 16))).is_exact());
  CHECK(cos(pi_times(1, 144)).is_exact());
}

TEST_CASE_METHOD(Numbers, "other bounded exact requests are balls", "[number][budget]") {
  // √ of a 256-bit-plus rational that is not a square: a ball at once (it took 284 s)
  Number big = pow(n(10), 10000) + n(1);
  Number r = sqrt(big);
  CHECK_FALSE(r.is_exact());
  CHECK(r.decimal(15) == "1e5000");
  // a square stays exact however large
  Number sq = sqrt(pow(n(10), 10000));
  CHECK(sq.is_exact());
  CHECK(sq == pow(n(10), 5000));
  // a power of an irrational past the 256th is a ball; the 256th is exact
  CHECK(pow(n(1) + sqrt(n(2)), 256).is_exact());
  Number p = pow(n(1) + sqrt(n(2)), 30000);
  CHECK_FALSE(p.is_exact());
  CHECK(p.decimal(6).rfind("e11483") != std::string::npos);  // 30000·log10(1+√2) = 11483.6
}

TEST_CASE_METHOD(Numbers, "a ball never turns exact, and decisions on balls use the radius", "[number][ball]") {
  Number b = sqrt(n(2)).to_approximate();
  Number z = b * b - n(2);
  CHECK_FALSE(z.is_exact());
  CHECK(z.is_zero());  // holds 0: decided as 0
  CHECK(z.sign() == 0);
  CHECK_THROWS_AS(n(1) / z, NumberError);
  CHECK_FALSE(pow(b, 0L).is_exact());
  CHECK(pow(b, 0L).is_one());
  // 0 times anything is exactly 0
  CHECK((n(0) * b).is_exact());
  // a ball around a small nonzero value is not 0
  Number tiny = b * pow(n(10), -40);
  CHECK_FALSE(tiny.is_zero());
  CHECK(tiny.sign() == 1);
}

TEST_CASE_METHOD(Numbers, "the same input gives the same digits", "[number][ball]") {
  // no clock and no machine in the budget: two contexts compute the same balls
  Context other;
  auto run = [](Context& c) {
    Number x = sin(Number::pi(c) * Number::rational(c, 17, 180));
    Number y = cos(Number::pi(c) * Number::rational(c, 23, 180));
    return (x * y + sqrt(Number::integer(c, 14))).decimal(15);
  };
  CHECK(run(ctx) == run(other));
  CHECK(run(ctx) == "4.01078695998338");  // mpmath: 4.0107869599833843…
}
