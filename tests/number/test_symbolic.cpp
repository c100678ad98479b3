// The symbolic kind of Number: polynomials and fractions in declared symbols over exact
// coefficients, the relations of atoms and assumptions, the canonical printed form, and subs,
// checked against direct exact evaluation on seeded random rationals.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "numbers.hpp"
#include "print/scalar.hpp"

namespace {

using qc::number::Number;
using qc::number::SymbolicError;

struct Symbolic : qc::test::Numbers {
  Number a = Number::symbol(ctx, "a");
  Number b = Number::symbol(ctx, "b");
  Number t = Number::symbol(ctx, "θ");
  Number v1 = Number::symbol(ctx, "v", "1");
  Number u1 = Number::symbol(ctx, "u", "1");
  std::string text(const Number& x, qc::print::Flavour f = qc::print::Flavour::unicode) {
    return qc::print::format_scalar(x.form(15, false), {f, true});
  }
};

}  // namespace

TEST_CASE_METHOD(Symbolic, "symbolic: like terms collect, and a value free of symbols is a number again",
                 "[number][symbolic]") {
  CHECK(a.is_symbolic());
  CHECK(a.is_exact());
  Number zero = a - a;
  CHECK_FALSE(zero.is_symbolic());
  CHECK(zero.is_zero());
  Number s = (a + b) * (a + b);
  CHECK(s == a * a + n(2) * a * b + b * b);
  CHECK(text(s) == "a² + 2a b + b²");
  CHECK(text(s, qc::print::Flavour::ascii) == "a^2 + 2*a*b + b^2");
  CHECK(text(s, qc::print::Flavour::latex) == "a^{2} + 2 a b + b^{2}");
  CHECK(text(a * b - v1 * u1) == "a b - v₁u₁");
  CHECK(text(v1 * u1, qc::print::Flavour::ascii) == "v1*u1");
  CHECK(text(v1 * u1, qc::print::Flavour::latex) == "v_{1} u_{1}");
  CHECK(text(t / n(2)) == "θ/2");
  CHECK(text(t / n(2), qc::print::Flavour::ascii) == "theta/2");
  CHECK(text(t / n(2), qc::print::Flavour::latex) == "\\frac{\\theta}{2}");
  // a negative leading term gives way to the first positive one; a common factor goes in front
  CHECK(text(b - a) == "b - a");
  CHECK(text(n(2) * b - n(2) * a) == "2(b - a)");
  CHECK(text(n(-2) * a - n(2) * b) == "-2(a + b)");
  CHECK(text(n(1) - n(2) * a * a - n(2) * b * b) == "1 - 2(a² + b²)");
  CHECK(text(a / n(2) + b / n(2)) == "(a + b)/2");
  CHECK(text(qc::number::expanded(n(2) * b - n(2) * a)) == "2b - 2a");
  CHECK(text(qc::number::expanded(n(2) * a + n(2) * b)) == "2a + 2b");
  // v₁ typed with its subscript is the component v₁ of a vector v
  CHECK(Number::symbol(ctx, "v₁") == v1);
  CHECK(text(Number::symbol(ctx, "x₁₂")) == "x₁₂");
  CHECK(text(Number::symbol(ctx, "x₁₂"), qc::print::Flavour::latex) == "x_{12}");
  CHECK(a != b);
  CHECK_FALSE(a == b);
}

TEST_CASE_METHOD(Symbolic, "symbolic: coefficients are any exact number", "[number][symbolic]") {
  Number r2 = sqrt(n(2));
  CHECK(text(r2 * a + r2 * a) == "2√2 a");
  CHECK(text(a / r2) == "a/√2");
  CHECK(text(pi() * a) == "π a");
  Number c = cos(pi_times(1, 8)) * a;
  CHECK(c / a == cos(pi_times(1, 8)));
  CHECK((r2 * a) * (r2 * a) == n(2) * a * a);
}

TEST_CASE_METHOD(Symbolic, "symbolic: fractions cancel their common factor", "[number][symbolic]") {
  Number f = (a * a - b * b) / (a + b);
  CHECK(text(f) == "a - b");
  CHECK(text(n(1) / (a + b)) == "1/(a + b)");
  CHECK(text(a / (n(2) * a * a + n(2) * b * b)) == "a/(2(a² + b²))");
  CHECK(text(-a / b) == "-a/b");
  CHECK(a / b * b == a);
  CHECK(n(1) / a + n(1) / b == (a + b) / (a * b));
  CHECK_THROWS_AS(a / (b - b), qc::number::NumberError);
}

TEST_CASE_METHOD(Symbolic, "symbolic: atoms and their relations", "[number][symbolic]") {
  Number c = cos(t / n(2)), s = sin(t / n(2));
  CHECK(c * c + s * s == n(1));
  CHECK_FALSE((c * c + s * s).is_symbolic());
  CHECK(text(c * c) == "1 - sin(θ/2)²");
  CHECK(text(c * s) == "cos(θ/2) sin(θ/2)");
  Number r = sqrt(a * a + b * b);
  CHECK(text(r) == "√(a² + b²)");
  CHECK(r * r == a * a + b * b);
  CHECK(pow(r, 2) == a * a + b * b);
  // the same argument gives the same atom
  CHECK(cos(t / n(2)) - c == n(0));
}

TEST_CASE_METHOD(Symbolic, "symbolic: what needs a number says which symbol it met", "[number][symbolic]") {
  CHECK_THROWS_AS(a.sign(), SymbolicError);
  try {
    (void)(a * b).to_double();
    FAIL("to_double of a symbol");
  } catch (const SymbolicError& e) {
    CHECK(e.detail() == "needs numbers: a is a symbol");
  }
  try {
    (void)compare(v1, n(1));
    FAIL("compare with a symbol");
  } catch (const SymbolicError& e) {
    CHECK(e.detail() == "needs numbers: v₁ is a symbol");
  }
  CHECK_THROWS_AS(atan2(a, n(1)), SymbolicError);
  CHECK_THROWS_AS(exp(a), SymbolicError);
  CHECK_THROWS_AS(tan(a), SymbolicError);
  CHECK_THROWS_AS(pow(n(2), a), SymbolicError);
  CHECK_THROWS_AS(a + Number::approximate(ctx, 0.5), SymbolicError);
}

TEST_CASE_METHOD(Symbolic, "symbolic: coefficients, factors, assumptions", "[number][symbolic]") {
  Number cube = (a + b) * (a + b) * (a + b);
  CHECK(qc::number::coefficient(cube, a, 2) == n(3) * b);
  CHECK(qc::number::coefficient(cube, b, 0) == a * a * a);
  CHECK(text(qc::number::factored(a * a - b * b)) == "(a + b)(a - b)");
  CHECK(text(qc::number::factored(n(6) * a * a * b + n(3) * a * b * b)) == "3a b (2a + b)");
  CHECK_THROWS_AS(qc::number::factored(sqrt(n(2)) * a + b), qc::number::NumberError);
  Number x = Number::symbol(ctx, "x"), y = Number::symbol(ctx, "y");
  REQUIRE(qc::number::assume_unit(ctx, {x, y}));
  CHECK(x * x + y * y == n(1));
  CHECK(text(x * x) == "1 - y²");
  CHECK_FALSE(qc::number::assume_unit(ctx, {x, a}));  // x has its relation already
  qc::number::clear_assumptions(ctx);
  CHECK(text(x * x) == "x²");
}

TEST_CASE_METHOD(Symbolic, "symbolic: subs agrees with direct exact evaluation", "[number][symbolic][property]") {
  std::mt19937 gen(20261216);
  auto rational = [&] {
    long p = static_cast<long>(gen() % 41) - 20, q = static_cast<long>(gen() % 9) + 1;
    return Number::rational(ctx, p, q);
  };
  // P(a, b) = (a + 2b − 1/3)³ (a − b) / (a² + b² + 1): a fraction, irrational coefficient too
  auto p = [&](const Number& x, const Number& y) {
    Number s = x + n(2) * y - q(1, 3);
    return s * s * s * (x - sqrt(n(2)) * y) / (x * x + y * y + n(1));
  };
  Number symbolic = p(a, b);
  for (int i = 0; i < 40; ++i) {
    Number x = rational(), y = rational();
    INFO("a = " << x.decimal(10) << ", b = " << y.decimal(10));
    Number got = qc::number::substitute(symbolic, {{a, x}, {b, y}});
    CHECK_FALSE(got.is_symbolic());
    CHECK(got == p(x, y));
  }
  // a partial substitution leaves a symbolic value that the rest completes
  Number half = qc::number::substitute(symbolic, {{a, q(1, 2)}});
  CHECK(half.is_symbolic());
  CHECK(qc::number::substitute(half, {{b, q(-3, 4)}}) == p(q(1, 2), q(-3, 4)));
  // atoms are computed again: cos(θ/2) at θ = π/3
  CHECK(qc::number::substitute(cos(t / n(2)) * sin(t / n(2)), {{t, pi_times(1, 3)}}) == sqrt(n(3)) / n(4));
}
