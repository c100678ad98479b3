// The operations the lesson after the lecture needs: fromvectors(u, v), the product matrices
// lmatrix and rmatrix, and the quaternion power q^p = exp(log(q) p), checked against values
// derived by hand and, for q^p, against Quaternion.js's test suite (its pow cases with a
// quaternion exponent, computed there in doubles).
#include <catch2/catch.hpp>

#include <string>

#include "capture.hpp"

using qc::test::eval1;

TEST_CASE("fromvectors: the shortest rotation between two directions", "[eval][next-lesson]") {
  // a quarter turn about z takes x to y: (cos π/4, sin π/4 z)
  CHECK(eval1("fromvectors([1, 0, 0], [0, 1, 0])") == "(1/√2, (0, 0, 1/√2))");
  // lengths do not matter; the same direction is the identity
  CHECK(eval1("fromvectors([2, 0, 0], [0, 5, 0])") == "(1/√2, (0, 0, 1/√2))");
  CHECK(eval1("fromvectors([1, 1, 0], [3, 3, 0])") == "(1, (0, 0, 0))");
  // 60° between (1, 0, 0) and (1, √3, 0): (cos 30°, sin 30° z) = (√3/2, (0, 0, 1/2))
  CHECK(eval1("fromvectors([1, 0, 0], [1, √3, 0])") == "(√3/2, (0, 0, 1/2))");
  // it takes u's direction to v's: R(q, u) = ‖u‖ v̂
  CHECK(eval1("u = [1, 2, 3]; v = [-2, 1, 0]; R(fromvectors(u, v), u) == ‖u‖ v / ‖v‖") == "true");
  CHECK(eval1("u = [1, 2, 2]; v = [0, 0, 1]; R(fromvectors(u, v), u)") == "(0, 0, 3)");
  // against u: the half turn about unit(u × e), e the basis vector of u's smallest component
  CHECK(eval1("fromvectors([1, 0, 0], [-1, 0, 0])") == "(0, (0, 0, 1))");           // e = y: x × y = z
  CHECK(eval1("fromvectors([0, 0, 2], [0, 0, -5])") == "(0, (0, 1, 0))");           // e = x: z × x = y
  CHECK(eval1("fromvectors([1, 2, 0], [-1, -2, 0])") == "(0, (2√5/5, -√5/5, 0))");  // e = z: (1, 2, 0) × z = (2, -1, 0)
  CHECK(eval1("fromvectors([0, 0, 0], [1, 0, 0])") == "error: fromvectors: the zero vector has no direction");
}

TEST_CASE("lmatrix and rmatrix: p q = L(p) q = R(q) p", "[eval][next-lesson]") {
  // by hand: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k
  CHECK(eval1("(1, (2, 3, 4)) (5, (6, 7, 8))") == "(-60, (12, 30, 24))");
  CHECK(eval1("lmatrix((1, (2, 3, 4))) (5, (6, 7, 8))") == "(-60, (12, 30, 24))");
  CHECK(eval1("rmatrix((5, (6, 7, 8))) (1, (2, 3, 4))") == "(-60, (12, 30, 24))");
  CHECK(eval1("lmatrix(i)") == "[[0, -1, 0, 0],\n [1, 0, 0, 0],\n [0, 0, 0, -1],\n [0, 0, 1, 0]]");
  CHECK(eval1("rmatrix(i)") == "[[0, -1, 0, 0],\n [1, 0, 0, 0],\n [0, 0, 0, 1],\n [0, 0, -1, 0]]");
  // exact with radicals, and L(p) L(q) = L(p q)
  CHECK(eval1("p = rot([0, 0, 1], π/2); q = rot([1, 0, 0], π/3); lmatrix(p) lmatrix(q) == lmatrix(p q)") == "true");
  CHECK(eval1("p = rot([0, 0, 1], π/2); q = rot([1, 0, 0], π/3); rmatrix(q) rmatrix(p) == rmatrix(p q)") == "true");
  CHECK(eval1("[[1, 0], [0, 1]] i") == "error: a matrix times a quaternion needs a 4×4 matrix, not 2×2");
}

TEST_CASE("q^p for a quaternion p is exp(log(q) p), as Quaternion.js computes it", "[eval][next-lesson]") {
  // Quaternion.js tests/quaternion.test.js, "should raise Quaternion to a Quaternion power" and
  // "should raise reals to quaternion powers"; its comparison tolerance is 1e-5
  const auto near = [](const std::string& q, const std::string& p, const std::string& expected) {
    INFO(q << " ^ " << p << " against " << expected);
    // ‖computed − expected‖² below 1e-10, written as a comparison of scalars
    const std::string text = "d = approx(" + q + "^" + p + ") - " + expected + "; norm2(d) * 10^10";
    const std::string out = eval1(text);
    REQUIRE(out.starts_with("≈"));
    CHECK(std::stod(out.substr(std::string("≈").size())) < 1.0);
  };
  near("(1, 4, 0, 0)", "(-2, 3, 0, 0)", "(-0.000030177061938851806, 0.0011015451057806702, 0, 0)");
  near("(1, 4, -3, 2)", "(4, 2, -3, 2)",
       "(4.023822744421112, -0.08808649248602358, 0.10799947333843203, -0.045858528052467734)");
  near("(-1, -1, 0, 4)", "(-4, 5, 1, 1.5)",
       "(0.00009562614911354535, 0.0010196374737841477, 0.0015348157881126755, -0.0007464390363321687)");
  near("(0, 2, 0, 0)", "(0, 1, 0, 0)", "(0.15990905692806803, 0.13282699942462048, 0, 0)");
  near("(0, 2, 0, 0)", "(0, 0, 1, 0)", "(-0.145615694487965, 0, 0.399409670603132, 0.905134235650981)");
  near("(0, 2, 0, 0)", "(0, 0, 0, 1)", "(-0.145615694487965, 0, -0.905134235650981, 0.399409670603132)");
  near("(0, 0, 2, 0)", "(0, 1, 0, 0)", "(-0.145615694487965, 0.399409670603132, 0, -0.905134235650981)");
  near("(0, 0, 2, 0)", "(0, 0, 1, 0)", "(0.159909056928068, 0, 0.13282699942462, 0)");
  near("(0, 0, 2, 0)", "(0, 0, 0, 1)", "(-0.145615694487965, 0.905134235650981, 0, 0.399409670603132)");
  near("(0, 0, 0, 2)", "(0, 1, 0, 0)", "(-0.145615694487965, 0.399409670603132, 0.905134235650981, 0)");
  near("(0, 0, 0, 2)", "(0, 0, 1, 0)", "(-0.145615694487965, -0.905134235650981, 0.399409670603132, 0)");
  near("(0, 0, 0, 2)", "(0, 0, 0, 1)", "(0.159909056928068, 0, 0, 0.13282699942462)");
  near("(-2)", "(4, 2, 1, 1.5)",
       "(-0.024695944127665907, 0.015530441791896946, -0.004473740387907085, 0.004654139181719533)");
  near("2", "(0, 1, 0, 0)", "(0.7692389013639721, 0.6389612763136348, 0, 0)");
  near("2", "(0, 0, 1, 0)", "(0.769238901363972, 0, 0.638961276313635, 0)");
  near("2", "(0, 0, 0, 1)", "(0.769238901363972, 0, 0, 0.638961276313635)");
  // the edge cases, exact: a real exponent, a base of 1, a base of 0
  CHECK(eval1("(0, 2, 0, 0)^(1, 0, 0, 0)") == "(0, (2, 0, 0))");
  CHECK(eval1("(0, 0, 2, 0)^(1, 0, 0, 0)") == "(0, (0, 2, 0))");
  CHECK(eval1("2^(1, 0, 0, 0)") == "(2, (0, 0, 0))");
  CHECK(eval1("1^(3, 4, 5, 9)") == "(1, (0, 0, 0))");
  CHECK(eval1("rot([0, 0, 1], π/2)^(1/2, 0, 0, 0) == rot([0, 0, 1], π/4)") == "true");
  CHECK(eval1("0^(1, 2, 3, 4)") == "(0, (0, 0, 0))");
  CHECK(eval1("0^(-1, 2, 3, 4)") ==
        "error: 0 to a quaternion power is defined only when the power's scalar part is positive");
  // pow is the function form
  CHECK(eval1("pow(2, (0, 1, 0, 0)) == 2^i") == "true");
}
