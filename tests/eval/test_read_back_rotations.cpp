// Every printed exact form reads back to the same value: seeded random rotations, their products
// and sums, Euler triples, matrices and rotated points, with angles that are multiples of 3°, 5°,
// 7.5°, 2π/7 and 2π/9 and axes with small integer entries, are printed in unicode and in ascii;
// the text, read back by quatcalc, compares equal to the value exactly. Values that print as
// decimals (past the budget or past a line) are not exact text and are counted apart.
//
// QUATCALC_READ_BACK_CASES raises the number of cases (the default keeps the ASan build quick).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>
#include <string>

#include "capture.hpp"

namespace {

std::string cat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view piece : pieces) out.append(piece);
  return out;
}

struct Generator {
  std::mt19937 rng;
  int pick(int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); }
  std::string axis() {
    int x, y, z;
    do {
      x = pick(5) - 2;
      y = pick(5) - 2;
      z = pick(5) - 2;
    } while (x == 0 && y == 0 && z == 0);
    return cat({"[", std::to_string(x), ", ", std::to_string(y), ", ", std::to_string(z), "]"});
  }
  std::string angle() {
    const int k = 1 + pick(11);
    switch (pick(5)) {
      case 0: return cat({std::to_string(3 * k), "°"});
      case 1: return cat({std::to_string(5 * k), "°"});
      case 2: return cat({std::to_string(k), "*7.5°"});
      case 3: return cat({std::to_string(k), "*2π/7"});
      default: return cat({std::to_string(k), "*2π/9"});
    }
  }
  std::string rotation() { return cat({"rot(", axis(), ", ", angle(), ")"}); }
  std::string value() {
    switch (pick(6)) {
      case 0: return rotation();
      case 1: return cat({rotation(), " * ", rotation()});
      case 2: return cat({rotation(), " + ", rotation()});
      case 3: {
        const char* seqs[] = {"ZYX", "XYZ", "zxz", "ZXZ"};
        const std::string a = std::to_string(15 * (pick(12) - 6)), b = std::to_string(15 * pick(6)),
                          c = std::to_string(15 * (pick(12) - 6));
        return cat({"fromeuler(\"", seqs[pick(4)], "\", ", a, "°, ", b, "°, ", c, "°)"});
      }
      case 4: return cat({"matrix(", rotation(), ")"});
      default:
        return cat({"R(", rotation(), ", [", std::to_string(pick(7) - 3), ", ", std::to_string(pick(5)), ", 1])"});
    }
  }
};

}  // namespace

TEST_CASE("printed rotations, products, Euler triples and matrices read back exactly", "[eval][read-back]") {
  int cases = 60;
  if (const char* n = std::getenv("QUATCALC_READ_BACK_CASES")) cases = std::atoi(n);
  Generator g{std::mt19937(19)};  // a fixed seed: the same cases every run
  int exact = 0;
  for (int i = 0; i < cases; ++i) {
    const std::string expr = g.value();
    for (const char* format : {"unicode", "ascii"}) {
      const std::string printed = qc::test::eval_line(cat({":format ", format, "\n", expr}));
      INFO(expr << " printed in " << format << " as " << printed);
      REQUIRE_FALSE(printed.starts_with("error"));
      if (printed.find("≈") != std::string::npos || printed.find('~') != std::string::npos) continue;
      // exactly the same value, under :exact strict so that no ball decides the comparison
      CHECK(qc::test::eval_line(cat({":exact strict\n(", printed, ") == (", expr, ")"})) == "true");
      if (std::string_view(format) == "unicode") ++exact;
    }
  }
  // more than half are exact text (the rest mix fields past the budget, or run past a line)
  CHECK(exact * 2 > cases);
}
