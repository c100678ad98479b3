// Unit tests of how a number prints: Number::form builds the canonical symbolic form and
// print::format_scalar writes it in the unicode, ascii and LaTeX flavours. Each expected string is
// the literal text of the document's style (1/√2 for cos(π/4), "2√2 - 1" with a spaced top-level
// sum, "(1+√5)/4" with an unspaced nested one, ≈ on rounded decimals).
#include <catch2/catch.hpp>

#include <string>

#include "number/number.hpp"
#include "print/scalar.hpp"

namespace {

using qc::number::Context;
using qc::number::Number;
using qc::print::Flavour;
using qc::print::ScalarStyle;

struct Printing {
  Context ctx;
  Number n(long value) { return Number::integer(ctx, value); }
  Number q(long num, long den) { return Number::rational(ctx, num, den); }
  Number pi() { return Number::pi(ctx); }

  static std::string text(const Number& x, Flavour flavour = Flavour::unicode, bool rationalize = false,
                          int digits = 15, bool mark_approximate = true) {
    return qc::print::format_scalar(x.form(digits, rationalize), ScalarStyle{flavour, mark_approximate});
  }
  static std::string ascii(const Number& x, bool rationalize = false) { return text(x, Flavour::ascii, rationalize); }
  static std::string latex(const Number& x, bool rationalize = false) { return text(x, Flavour::latex, rationalize); }
};

}  // namespace

TEST_CASE_METHOD(Printing, "rationals print as fractions", "[print][number]") {
  CHECK(text(q(1, 2)) == "1/2");
  CHECK(ascii(q(1, 2)) == "1/2");
  CHECK(latex(q(1, 2)) == "\\frac{1}{2}");
  CHECK(text(q(-1, 2)) == "-1/2");
  CHECK(ascii(q(-1, 2)) == "-1/2");
  CHECK(latex(q(-1, 2)) == "-\\frac{1}{2}");
  CHECK(text(n(0)) == "0");
  CHECK(text(n(-7)) == "-7");
  CHECK(text(Number::parse_decimal(ctx, "3.25")) == "13/4");
  CHECK(text(Number::parse_decimal(ctx, "2E+5")) == "200000");
}

TEST_CASE_METHOD(Printing, "cos(π/4) prints as the document's 1/√2, or √2/2 rationalised", "[print][number]") {
  Number c = cos(pi() / n(4));
  CHECK(text(c) == "1/√2");
  CHECK(ascii(c) == "1/sqrt(2)");
  CHECK(latex(c) == "\\frac{1}{\\sqrt{2}}");
  CHECK(text(c, Flavour::unicode, true) == "√2/2");
  CHECK(ascii(c, true) == "sqrt(2)/2");
  CHECK(latex(c, true) == "\\frac{\\sqrt{2}}{2}");
  CHECK(text(-c) == "-1/√2");
  CHECK(text(-c, Flavour::unicode, true) == "-√2/2");
  // √2/4 = 1/(2√2): the denominator is a product, so it takes parentheses.
  CHECK(text(sqrt(n(2)) / n(4)) == "1/(2√2)");
  CHECK(ascii(sqrt(n(2)) / n(4)) == "1/(2*sqrt(2))");
}

TEST_CASE_METHOD(Printing, "quadratic surds", "[print][number]") {
  Number c6 = cos(pi() / n(6));
  CHECK(text(c6) == "√3/2");
  CHECK(ascii(c6) == "sqrt(3)/2");
  CHECK(latex(c6) == "\\frac{\\sqrt{3}}{2}");
  Number c5 = cos(pi() / n(5));
  CHECK(text(c5) == "(1+√5)/4");
  CHECK(ascii(c5) == "(1+sqrt(5))/4");
  CHECK(latex(c5) == "\\frac{1+\\sqrt{5}}{4}");
  Number s = n(2) * sqrt(n(2)) - n(1);
  CHECK(text(s) == "2√2 - 1");
  CHECK(ascii(s) == "2*sqrt(2) - 1");
  CHECK(latex(s) == "2 \\sqrt{2} - 1");
  Number r12 = sqrt(n(12));
  CHECK(text(r12) == "2√3");
  CHECK(ascii(r12) == "2*sqrt(3)");
  CHECK(latex(r12) == "2 \\sqrt{3}");
  CHECK(text(cos(n(2) * pi() / n(5))) == "(√5-1)/4");
  CHECK(text(tan(pi() / n(12))) == "2 - √3");
  CHECK(text(n(1) / (n(1) + sqrt(n(2)))) == "√2 - 1");
  CHECK(text(pow(sqrt(n(2)) + sqrt(n(3)), 2L)) == "5 + 2√6");
  CHECK(text(n(-2) * sqrt(n(2))) == "-2√2");
  CHECK(text(sqrt(n(2)) * sqrt(n(3))) == "√6");
  CHECK(text(sqrt(n(2)) + sqrt(n(3))) == "√2 + √3");
  CHECK(ascii(sqrt(n(2)) + sqrt(n(3))) == "sqrt(2) + sqrt(3)");
}

TEST_CASE_METHOD(Printing, "nested radicals", "[print][number]") {
  Number c8 = cos(pi() / n(8));
  CHECK(text(c8) == "√(2+√2)/2");
  CHECK(ascii(c8) == "sqrt(2+sqrt(2))/2");
  CHECK(latex(c8) == "\\frac{\\sqrt{2+\\sqrt{2}}}{2}");
  CHECK(text(sin(pi() / n(8))) == "√(2-√2)/2");
  CHECK(text(sin(pi() / n(5))) == "√(10-2√5)/4");
  Number cube = pow(n(2), q(1, 3));
  CHECK(text(cube) == "∛2");
  CHECK(ascii(cube) == "2^(1/3)");
  CHECK(latex(cube) == "\\sqrt[3]{2}");
}

TEST_CASE_METHOD(Printing, "rational multiples of π", "[print][number]") {
  Number a = n(3) * pi() / n(4);
  CHECK(text(a) == "3π/4");
  CHECK(ascii(a) == "3*pi/4");
  CHECK(latex(a) == "\\frac{3 \\pi}{4}");
  CHECK(text(pi()) == "π");
  CHECK(ascii(pi()) == "pi");
  CHECK(latex(pi()) == "\\pi");
  CHECK(text(-pi() / n(2)) == "-π/2");
  CHECK(text(n(2) * pi()) == "2π");
  CHECK(text(atan2(n(-1), n(-1))) == "-3π/4");
  CHECK(text(pi() + n(1)) == "1 + π");
  CHECK(ascii(pi() + n(1)) == "1 + pi");
  CHECK(latex(atan2(n(-1), n(-1))) == "-\\frac{3 \\pi}{4}");
}

TEST_CASE_METHOD(Printing, "algebraic numbers with no radical form print as cos(pπ/q)", "[print][number]") {
  Number c = cos(pi() / n(16));
  CHECK(text(c) == "cos(π/16)");
  CHECK(ascii(c) == "cos(pi/16)");
  CHECK(latex(c) == "\\cos\\left(\\frac{\\pi}{16}\\right)");
  CHECK(text(cos(pi() / n(7))) == "cos(π/7)");
  ctx.limits.strict = true;  // degree 96, past the budget
  CHECK(text(cos(pi() / n(360))) == "cos(π/360)");
}

TEST_CASE_METHOD(Printing, "rounded decimals carry ≈ and 15 significant digits", "[print][number]") {
  Number c = cos(n(1));
  CHECK(text(c) == "≈0.54030230586814");
  CHECK(ascii(c) == "~0.54030230586814");
  CHECK(latex(c) == "\\approx 0.54030230586814");
  CHECK(text(c, Flavour::unicode, false, 15, false) == "0.54030230586814");
  CHECK(text(c, Flavour::ascii, false, 15, false) == "0.54030230586814");
  CHECK(text(c, Flavour::latex, false, 15, false) == "0.54030230586814");
  CHECK(text(c, Flavour::unicode, false, 5) == "≈0.5403");
  CHECK(q(1, 3).decimal(15) == "0.333333333333333");
  CHECK(text(Number::approximate(ctx, -0.5)) == "≈-0.5");
  CHECK(text(Number::approximate(ctx, 0.5) + q(1, 2)) == "≈1");
  Number tiny = Number::approximate(ctx, 1e-20);
  CHECK(text(tiny) == "≈1e-20");
  CHECK(latex(tiny) == "\\approx 1 \\cdot 10^{-20}");
  CHECK(text(Number::approximate(ctx, 1.2345e20)) == "≈1.2345e20");
  CHECK(text(sqrt(pi())) == "√π");  // the square root of a value written exactly is written so
  CHECK(sqrt(pi()).is_exact());
  // exact, but with no closed form the printer finds: √cos(π/7) = 0.9491937989169648…
  CHECK(text(sqrt(cos(pi() / q(7, 1)))) == "≈0.949193798916965");
  CHECK(ctx.events.pending().empty());
}
