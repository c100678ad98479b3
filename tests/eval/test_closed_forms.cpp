// Exact values print in closed form (issue: exact means exact), and the answers that were wrong
// are right. Each expected form is derived by hand from an identity named beside it and was
// checked against double arithmetic in Python; none is quatcalc's own output taken as truth.
#include <catch2/catch.hpp>

#include <string>

#include "capture.hpp"

using qc::test::eval_line;

TEST_CASE("elements of the fields of trigonometry print in closed form", "[eval][closed-form]") {
  // cos²(π/24) = (1 + cos(π/12))/2 and cos(π/12) = (√6 + √2)/4
  CHECK(eval_line("cos(π/24)^2") == "(4+√2+√6)/8");
  // cos²(π/7) = 1/2 + cos(2π/7)/2: no real radicals exist, the sum of cosines is the closed form
  CHECK(eval_line("cos(π/7)^2") == "1/2 + cos(2π/7)/2");
  CHECK(eval_line("cos(π/7) + 1") == "1 + cos(π/7)");
  CHECK(eval_line("2cos(π/7)") == "2cos(π/7)");
  CHECK(eval_line("2 - cos(π/7)") == "2 - cos(π/7)");
  CHECK(eval_line("sin(π/36) + 1") == "1 + sin(π/36)");
  // √2·cos(π/17) = 2cos(π/4)cos(π/17) = cos(π/4 − π/17) + cos(π/4 + π/17)
  CHECK(eval_line("√2*cos(π/17)") == "cos(13π/68) + cos(21π/68)");
  // cos(π/8)cos(π/12) = (cos(π/24) + cos(5π/24))/2, product to sum
  CHECK(eval_line("cos(π/8)*cos(π/12)") == "cos(π/24)/2 + cos(5π/24)/2");
  // (cos(π/8), sin(π/8) z)(cos(π/12), sin(π/12) x) = (c₁c₂, (c₁s₂, s₁s₂, s₁c₂)), each product
  // a sum of cosines of multiples of π/24 (0.89239910083, 0.23911761839, 0.09904576054, 0.36964381061)
  CHECK(eval_line("rot([0,0,1], 45°)*rot([1,0,0], 30°)") ==
        "(cos(π/24)/2 + cos(5π/24)/2, (cos(5π/24)/2 + cos(7π/24)/2 - cos(π/8)/2, cos(π/24)/2 - cos(5π/24)/2, "
        "cos(π/8)/2 - cos(5π/24)/2 + cos(7π/24)/2))");
  // Rodrigues: the diagonal (1 + 2c)/3, the rest (1 − c)/3 ∓ s/√3 with c = s = 1/√2
  CHECK(eval_line("matrix(rot([1,1,1], 45°))") ==
        "[[(1+√2)/3, (2-√2-√6)/6, (2-√2+√6)/6], [(2-√2+√6)/6, (1+√2)/3, (2-√2-√6)/6], "
        "[(2-√2-√6)/6, (2-√2+√6)/6, (1+√2)/3]]");
  // Rodrigues with n = (1, 2, 3)/√14 and θ = π/6: (3.60047785615, 0.20336353912, 0.99759835520)
  CHECK(eval_line("R(rot([1,2,3], π/6), [3,-1,2])") == "((2+5√3+√14)/4, (4-4√3+√14)/4, (6+√3-√14)/4)");
  // what printed in closed form before keeps its form
  CHECK(eval_line("rot([1, 2, 3], π/6)") == "(√(2+√3)/2, (√(28-14√3)/28, √(28-14√3)/14, 3√(28-14√3)/28))");
  CHECK(eval_line("cos(π/24)") == "cos(π/24)");
  for (const char* euler : {"fromeuler(\"XYZ\", 30°, 45°, 60°)", "fromeuler(\"ZYX\", π/3, π/4, π/6)"}) {
    INFO(euler);
    CHECK(eval_line(euler).find("≈") == std::string::npos);
  }
}

TEST_CASE("roots of rationals and their fields print in closed form", "[eval][closed-form]") {
  CHECK(eval_line("∛2 + 1") == "1 + ∛2");
  CHECK(eval_line("(1 + ∛2)^2") == "1 + 2∛2 + ∛4");  // 1 + 2∛2 + ∛2²
  CHECK(eval_line("∜2 + 1") == "1 + ∜2");
  CHECK(eval_line("π∛2") == "π∛2");
  // 264³ = 18399744 and 18399744·4 = 73598976: ∛(73598976/125) = 264∛4/5
  CHECK(eval_line("∛(73598976/125)") == "264∛4/5");
  CHECK(eval_line("∛(1/2)") == "∛4/2");  // ∛(1/2) = ∛(4/8)
  // π first, then the roots, however the value was made: the text prints back as itself
  CHECK(eval_line("2√15π^3") == "2π^3√15");
  CHECK(eval_line("2π^3√15") == "2π^3√15");
  CHECK(eval_line("sqrt(π)") == "√π");
}

TEST_CASE("atan2 and Euler angles at ±π follow the rule for balls", "[eval][closed-form][balls]") {
  // y's ball contains 0, so y counts as 0: atan2(0, −1) = π, the end of (−π, π] that is included
  CHECK(eval_line("atan2(sin(17°) - sin(17°), -1)") == "≈3.14159265358979");
  CHECK(eval_line(":mode approx\natan2(sin(π), -1)") == "3.14159265358979");
  // a tool pointing down: roll π, which printed ≈0e1 (JSON 2π)
  CHECK(eval_line("euler(fromeuler(\"ZYX\", 31°, 1°, 180°), \"ZYX\")") ==
        "(≈0.541052068118242, ≈0.0174532925199433, ≈3.14159265358979)");
  // a rotation by π about each axis, exact, as a ball and in --approx, in several sequences
  for (const char* seq : {"ZYX", "XYZ", "ZXZ", "xyz"}) {
    for (const char* axis : {"[1,0,0]", "[0,1,0]", "[0,0,1]"}) {
      for (const char* mode : {"", "approx", ":mode approx\n"}) {
        std::string q = std::string("rot(") + axis + ", π)";
        if (std::string(mode) == "approx") q = "approx(" + q + ")";
        std::string prefix = std::string(mode) == ":mode approx\n" ? mode : "";
        // the angles give the same rotation back (q or −q: compare what they do to a point)
        std::string out = eval_line(prefix + "e = euler(" + q + ", \"" + seq + "\"); R(fromeuler(\"" + seq +
                                "\", e.x, e.y, e.z), [1, 2, 3]) == R(" + q + ", [1, 2, 3])");
        INFO(seq << " " << axis << " " << mode << ": " << out);
        CHECK(out.find("true") != std::string::npos);
        // every angle in (−π, π]: none is 2π, none is −π
        std::string angles = eval_line(prefix + "euler(" + q + ", \"" + seq + "\")");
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
  CHECK(eval_line("x = approx(π)*10^30; cos(x) + 2").starts_with(lost));
  CHECK(eval_line("x = approx(π)*10^30; norm(rot([0,0,1], x))").starts_with(lost));
  CHECK(eval_line("x = approx(π)*10^30; rot([0,0,1], x) == 1").starts_with(lost));
  CHECK(eval_line("x = approx(π)*10^30; R(rot([0,0,1], x), [1,0,0])").starts_with(lost));
  // a ball around 0 as narrow as the working precision is 0, by the documented rule
  CHECK(eval_line("sin(17°) - sin(17°) == 0") == "true");
}

TEST_CASE("gimbal lock is decided on the ball, not with a fixed tolerance", "[eval][closed-form][balls]") {
  // pitch π/2 − 10⁻¹⁰ is not locked: the angles (0.3, 0.2) come back, at 30 digits too
  CHECK(eval_line("euler(fromeuler(\"ZYX\", 0.3, π/2 - 1e-10, 0.2), \"ZYX\")") ==
        "(≈0.3, ≈1.5707963266949, ≈0.2)");
  CHECK(eval_line(":digits 30\neuler(fromeuler(\"ZYX\", 0.3, π/2 - 1e-10, 0.2), \"ZYX\")") ==
        "(≈0.3, ≈1.57079632669489661923132169164, ≈0.2)");
  // at π/2 exactly it is: the first angle is then 0.3 − 0.2
  CHECK(eval_line("euler(fromeuler(\"ZYX\", 0.3, π/2, 0.2), \"ZYX\")") == "(≈0.1, ≈1.5707963267949, ≈0)");
}

TEST_CASE("roots and powers of balls", "[eval][closed-form][balls]") {
  CHECK(eval_line(":mode approx\n∛(-8)") == "-2");  // ∛ of a negative ball, as exact mode gives −2
  CHECK(eval_line(":mode approx\n∛27") == "3");
  CHECK(eval_line("approx(1)^(-9223372036854775808)") == "≈1");  // |LONG_MIN| without overflow
  CHECK(eval_line("approx(2)^(-9223372036854775808)") == "≈7.24148462211175e-2776511644261678567");
}
