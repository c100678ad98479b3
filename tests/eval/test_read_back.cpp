// Printed values read back: random exact scalars (sums, products and quotients of integers, square,
// cube and fourth roots, π and cos(pπ/q)) and tuples of them are printed, the printed text is
// evaluated again, and it must be the same value and print the same. The printer writes ∛2, ∜2,
// π√2 and 3π√5/7, so the parser reads them.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "capture.hpp"

using qc::test::eval1;

namespace {

// The pieces joined (g++ 12 warns falsely on chains of "literal" + std::string temporaries).
std::string cat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view piece : pieces) out.append(piece);
  return out;
}

// A random exact expression of at most `depth` levels of + - * /.
std::string random_expression(std::mt19937& rng, int depth) {
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  if (depth == 0 || pick(3) == 0) {
    const std::string n = std::to_string(2 + pick(11));
    switch (pick(9)) {
      case 0: return n;
      case 1: return cat({std::to_string(1 + pick(40)), "/", n});
      case 2: return cat({"sqrt(", n, ")"});
      case 3: return cat({n, "^(1/3)"});
      case 4: return cat({n, "^(1/4)"});
      case 5: return "pi";
      case 6: return cat({std::to_string(1 + pick(5)), "*pi/", n});
      case 7: return cat({"cos(pi/", std::to_string(3 + pick(6)), ")"});
      default: return cat({"pi^", std::to_string(2 + pick(2))});
    }
  }
  const char* ops[] = {" + ", " - ", " * ", " / "};
  const std::string lhs = random_expression(rng, depth - 1);
  const std::string rhs = random_expression(rng, depth - 1);
  return cat({"(", lhs, ops[pick(4)], rhs, ")"});
}

}  // namespace

TEST_CASE("printed exact scalars and tuples read back as the same value", "[eval][read-back]") {
  // Under :exact strict: the differences mix fields past the budget (∛7/√12 less
  // (49/1728)^(1/6) works in degree 36), where balls would leave ≈0 and prove nothing.
  const auto eval1 = [](const std::string& text) { return qc::test::eval1(":exact strict\n" + text); };
  std::mt19937 rng(15);  // a fixed seed: the same cases every run
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    std::string expr = random_expression(rng, 3);
    if (i % 4 == 0) {
      const std::string x = random_expression(rng, 1);
      const std::string z = random_expression(rng, 1);
      expr = cat({"(", expr, ", [", x, ", 0, ", z, "])"});
    }
    const std::string printed = eval1(expr);
    // errors (a division by zero) and values printed as decimals are not exact text
    if (printed.starts_with("error") || printed.find("≈") != std::string::npos) continue;
    INFO(expr << " printed as " << printed);
    const std::string zero = i % 4 == 0 ? "(0, (0, 0, 0))" : "0";
    CHECK(eval1(cat({"(", printed, ") - (", expr, ")"})) == zero);
    // Printed again, the value may order its factors differently (2√15π^3 comes back as
    // 2π^3√15), but that text reads back too.
    const std::string again = eval1(printed);
    CHECK(eval1(cat({"(", again, ") - (", printed, ")"})) == zero);
    ++checked;
  }
  // of 400: the others divide by zero or print as decimals (209 before the closed forms of roots
  // of sums, of fields Q(ⁿ√c) and of sums of cosines)
  CHECK(checked == 369);
}

TEST_CASE("what the printer writes for roots and π reads back", "[eval][read-back]") {
  CHECK(eval1("∛2") == "∛2");
  CHECK(eval1("∜2") == "∜2");
  CHECK(eval1("∛2 ^ 3") == "2");
  CHECK(eval1("∜2 * ∜8") == "2");
  CHECK(eval1("π√2") == "π√2");
  CHECK(eval1("π√2 - pi*sqrt(2)") == "0");
  CHECK(eval1("3π√5/7 - 3*pi*sqrt(5)/7") == "0");
  CHECK(eval1("π^2√3 - pi^2*sqrt(3)") == "0");
  CHECK(eval1("(1-40π√3-40π√15)/(3+π)") == "(1-40π√3-40π√15)/(3+π)");
  CHECK(eval1("∛(-8)") == "-2");
  CHECK(eval1("∜(-16)") == "error: fourth root of a negative number");
  CHECK(eval1("∛[1, 2, 3]") == "error: ∛ takes a scalar, got a vector");
  // π multiplies only a root sign after it; other names and a closing parenthesis still do not
  CHECK(eval1("2π∛3 - 2*pi*3^(1/3)") == "0");
  CHECK(eval1("π 2").starts_with("error: expected an operator or end of statement, found number '2'"));
  CHECK(eval1("π i") == "(0, (π, 0, 0))");  // two operands side by side are a product: q x q⁻¹
  CHECK(eval1("x = 2; x √2") == "2√2");
  CHECK(eval1("(2)π") == "2π");  // a closing bracket before a name is a product: sin(θ/2) v
}
