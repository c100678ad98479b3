// Exact values print in closed form (issue: exact means exact), and the answers that were wrong
// are right. Each expected form is derived by hand from an identity named beside it and was
// checked against double arithmetic in Python; none is quatcalc's own output taken as truth.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "capture.hpp"

namespace {

// One statement's printed value on one line (a long tuple or matrix wraps, with an indent, at
// 80 columns), or "error: MESSAGE"; warnings (gimbal lock) are not errors.
std::string eval1(const std::string& text) {
  qc::lang::Session session;
  std::vector<std::string> diagnostics;
  auto values = qc::test::eval_in(session, text, &diagnostics);
  for (const std::string& d : diagnostics)
    if (auto at = d.find("error: "); at != std::string::npos) return d.substr(at);
  std::string out, printed = values.empty() ? std::string("<nothing>") : values.back();
  for (std::size_t i = 0; i < printed.size(); ++i) {
    if (printed[i] != '\n') {
      out += printed[i];
      continue;
    }
    out += ' ';
    while (i + 1 < printed.size() && printed[i + 1] == ' ') ++i;
  }
  return out;
}

}  // namespace

TEST_CASE("elements of the fields of trigonometry print in closed form", "[eval][closed-form]") {
  // cos²(π/24) = (1 + cos(π/12))/2 and cos(π/12) = (√6 + √2)/4
  CHECK(eval1("cos(π/24)^2") == "(4+√2+√6)/8");
  // cos²(π/7) = 1/2 + cos(2π/7)/2: no real radicals exist, the sum of cosines is the closed form
  CHECK(eval1("cos(π/7)^2") == "1/2 + cos(2π/7)/2");
  CHECK(eval1("cos(π/7) + 1") == "1 + cos(π/7)");
  CHECK(eval1("2cos(π/7)") == "2cos(π/7)");
  CHECK(eval1("2 - cos(π/7)") == "2 - cos(π/7)");
  CHECK(eval1("sin(π/36) + 1") == "1 + sin(π/36)");
  // √2·cos(π/17) = 2cos(π/4)cos(π/17) = cos(π/4 − π/17) + cos(π/4 + π/17)
  CHECK(eval1("√2*cos(π/17)") == "cos(13π/68) + cos(21π/68)");
  // cos(π/8)cos(π/12) = (cos(π/24) + cos(5π/24))/2, product to sum
  CHECK(eval1("cos(π/8)*cos(π/12)") == "cos(π/24)/2 + cos(5π/24)/2");
  // (cos(π/8), sin(π/8) z)(cos(π/12), sin(π/12) x) = (c₁c₂, (c₁s₂, s₁s₂, s₁c₂)), each product
  // a sum of cosines of multiples of π/24 (0.89239910083, 0.23911761839, 0.09904576054, 0.36964381061)
  CHECK(eval1("rot([0,0,1], 45°)*rot([1,0,0], 30°)") ==
        "(cos(π/24)/2 + cos(5π/24)/2, (cos(5π/24)/2 + cos(7π/24)/2 - cos(π/8)/2, cos(π/24)/2 - cos(5π/24)/2, "
        "cos(π/8)/2 - cos(5π/24)/2 + cos(7π/24)/2))");
  // Rodrigues: the diagonal (1 + 2c)/3, the rest (1 − c)/3 ∓ s/√3 with c = s = 1/√2
  CHECK(eval1("matrix(rot([1,1,1], 45°))") ==
        "[[(1+√2)/3, (2-√2-√6)/6, (2-√2+√6)/6], [(2-√2+√6)/6, (1+√2)/3, (2-√2-√6)/6], "
        "[(2-√2-√6)/6, (2-√2+√6)/6, (1+√2)/3]]");
  // Rodrigues with n = (1, 2, 3)/√14 and θ = π/6: (3.60047785615, 0.20336353912, 0.99759835520)
  CHECK(eval1("R(rot([1,2,3], π/6), [3,-1,2])") == "((2+5√3+√14)/4, (4-4√3+√14)/4, (6+√3-√14)/4)");
  // what printed in closed form before keeps its form
  CHECK(eval1("rot([1, 2, 3], π/6)") == "(√(2+√3)/2, (√(28-14√3)/28, √(28-14√3)/14, 3√(28-14√3)/28))");
  CHECK(eval1("cos(π/24)") == "cos(π/24)");
  for (const char* euler : {"fromeuler(\"XYZ\", 30°, 45°, 60°)", "fromeuler(\"ZYX\", π/3, π/4, π/6)"}) {
    INFO(euler);
    CHECK(eval1(euler).find("≈") == std::string::npos);
  }
}

TEST_CASE("roots of rationals and their fields print in closed form", "[eval][closed-form]") {
  CHECK(eval1("∛2 + 1") == "1 + ∛2");
  CHECK(eval1("(1 + ∛2)^2") == "1 + 2∛2 + ∛4");  // 1 + 2∛2 + ∛2²
  CHECK(eval1("∜2 + 1") == "1 + ∜2");
  CHECK(eval1("π∛2") == "π∛2");
  // 264³ = 18399744 and 18399744·4 = 73598976: ∛(73598976/125) = 264∛4/5
  CHECK(eval1("∛(73598976/125)") == "264∛4/5");
  CHECK(eval1("∛(1/2)") == "∛4/2");  // ∛(1/2) = ∛(4/8)
  // π first, then the roots, however the value was made: the text prints back as itself
  CHECK(eval1("2√15π^3") == "2π^3√15");
  CHECK(eval1("2π^3√15") == "2π^3√15");
  CHECK(eval1("sqrt(π)") == "√π");
}

TEST_CASE("atan2 and Euler angles at ±π follow the rule for balls", "[eval][closed-form][balls]") {
  // y's ball contains 0, so y counts as 0: atan2(0, −1) = π, the end of (−π, π] that is included
  CHECK(eval1("atan2(sin(17°) - sin(17°), -1)") == "≈3.14159265358979");
  CHECK(eval1(":mode approx\natan2(sin(π), -1)") == "3.14159265358979");
  // a tool pointing down: roll π, which printed ≈0e1 (JSON 2π)
  CHECK(eval1("euler(fromeuler(\"ZYX\", 31°, 1°, 180°), \"ZYX\")") ==
        "(≈0.541052068118242, ≈0.0174532925199433, ≈3.14159265358979)");
  // a rotation by π about each axis, exact, as a ball and in --approx, in several sequences
  for (const char* seq : {"ZYX", "XYZ", "ZXZ", "xyz"}) {
    for (const char* axis : {"[1,0,0]", "[0,1,0]", "[0,0,1]"}) {
      for (const char* mode : {"", "approx", ":mode approx\n"}) {
        std::string q = std::string("rot(") + axis + ", π)";
        if (std::string(mode) == "approx") q = "approx(" + q + ")";
        std::string prefix = std::string(mode) == ":mode approx\n" ? mode : "";
        // the angles give the same rotation back (q or −q: compare what they do to a point)
        std::string out = eval1(prefix + "e = euler(" + q + ", \"" + seq + "\"); R(fromeuler(\"" + seq +
                                "\", e.x, e.y, e.z), [1, 2, 3]) == R(" + q + ", [1, 2, 3])");
        INFO(seq << " " << axis << " " << mode << ": " << out);
        CHECK(out.find("true") != std::string::npos);
        // every angle in (−π, π]: none is 2π, none is −π
        std::string angles = eval1(prefix + "euler(" + q + ", \"" + seq + "\")");
        INFO(angles);
        CHECK(angles.find("6.28") == std::string::npos);
        CHECK(angles.find("-3.14") == std::string::npos);
        CHECK(angles.find("-π") == std::string::npos);
      }
    }
  }
}

TEST_CASE("a ball that lost its digits is refused, not printed", "[eval][closed-form][balls]") {
  const std::string lost = "error: the approximate result has lost its digits";
  // approx(π)·10³⁰ is known to ±2.6e5: its cosine is anywhere in [−1, 1]
  CHECK(eval1("x = approx(π)*10^30; cos(x) + 2").starts_with(lost));
  CHECK(eval1("x = approx(π)*10^30; norm(rot([0,0,1], x))").starts_with(lost));
  CHECK(eval1("x = approx(π)*10^30; rot([0,0,1], x) == 1").starts_with(lost));
  CHECK(eval1("x = approx(π)*10^30; R(rot([0,0,1], x), [1,0,0])").starts_with(lost));
  // a ball around 0 as narrow as the working precision is 0, by the documented rule
  CHECK(eval1("sin(17°) - sin(17°) == 0") == "true");
}

TEST_CASE("gimbal lock is decided on the ball, not with a fixed tolerance", "[eval][closed-form][balls]") {
  // pitch π/2 − 10⁻¹⁰ is not locked: the angles (0.3, 0.2) come back, at 30 digits too
  CHECK(eval1("euler(fromeuler(\"ZYX\", 0.3, π/2 - 1e-10, 0.2), \"ZYX\")") ==
        "(≈0.3, ≈1.5707963266949, ≈0.2)");
  CHECK(eval1(":digits 30\neuler(fromeuler(\"ZYX\", 0.3, π/2 - 1e-10, 0.2), \"ZYX\")") ==
        "(≈0.3, ≈1.57079632669489661923132169164, ≈0.2)");
  // at π/2 exactly it is: the first angle is then 0.3 − 0.2
  CHECK(eval1("euler(fromeuler(\"ZYX\", 0.3, π/2, 0.2), \"ZYX\")") == "(≈0.1, ≈1.5707963267949, ≈0)");
}

TEST_CASE("roots and powers of balls", "[eval][closed-form][balls]") {
  CHECK(eval1(":mode approx\n∛(-8)") == "-2");  // ∛ of a negative ball, as exact mode gives −2
  CHECK(eval1(":mode approx\n∛27") == "3");
  CHECK(eval1("approx(1)^(-9223372036854775808)") == "≈1");  // |LONG_MIN| without overflow
  CHECK(eval1("approx(2)^(-9223372036854775808)") == "≈7.24148462211175e-2776511644261678567");
}
