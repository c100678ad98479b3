// The rotation toolkit through the language: matrix literals and their operators, string
// options, real powers of quaternions, gimbal-lock warnings, and the errors of each.
#include <catch2/catch.hpp>

#include "capture.hpp"

using qc::test::eval1;
using qc::test::eval_in;

TEST_CASE("matrix literals, operators and their errors", "[eval][matrix]") {
  CHECK(eval1("[[1, 2], [3, 4]]") == "[[1, 2],\n [3, 4]]");
  CHECK(eval1("[[1, 2], [3, 4]] * [[0, 1], [1, 0]]") == "[[2, 1],\n [4, 3]]");
  CHECK(eval1("[[0, -1, 0], [1, 0, 0], [0, 0, 1]] * [1, 2, 3]") == "(-2, 1, 3)");
  CHECK(eval1("2 * [[1, 0], [0, 1]] - [[1, 0], [0, 1]]") == "[[1, 0],\n [0, 1]]");
  CHECK(eval1("[[1, 2], [3, 4]] / 2") == "[[1/2, 1],\n [3/2, 2]]");
  // det by hand: 2·(3·5 − 1·0) − 0 + 1·(1·0 − 3·4) = 30 − 12 = 18
  CHECK(eval1("det([[2, 0, 1], [1, 3, 1], [4, 0, 5]])") == "18");
  CHECK(eval1("det([[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 3, 0], [0, 0, 0, 4]])") == "24");
  // exact through Eigen's closed forms: expanded by hand along the last row, √2·1·1·π − 0
  CHECK(eval1("det([[√2, 1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, π]])") == "π√2");
  CHECK(eval1("det([[1, √3], [√3, 1]])") == "-2");
  CHECK(eval1("[[1, 2], [3, 4]] * [[0, 1], [1, 0]]") == "[[2, 1],\n [4, 3]]");
  CHECK(eval1("[[1, 0, 0], [0, 0, -1], [0, 1, 0]] * [1, 2, 3]") == "(1, -3, 2)");
  CHECK(eval1("transpose([[1, 2, 3], [4, 5, 6]])") == "[[1, 4],\n [2, 5],\n [3, 6]]");
  CHECK(eval1("[[1, 2], [3]]") == "error: row 2 has 1 entries, row 1 has 2");
  CHECK(eval1("[[1, i], [3, 4]]") == "error: a matrix entry must be a scalar, got a quaternion");
  CHECK(eval1("[[1, 2, 3, 4, 5]]") == "error: a matrix has at most 4 rows and 4 columns, got 1×5");
  CHECK(eval1("[[1, 2], [3, 4]] * [[1, 2, 3]]") == "error: cannot multiply a 2×2 and a 1×3 matrix");
  CHECK(eval1("[[1, 2], [3, 4]] + i") == "error: cannot add a matrix and a quaternion");
  CHECK(eval1("[[1, 2], [3, 4]] * [1, 2, 3]") == "error: a matrix times a vector needs a 3×3 matrix, not 2×2");
  CHECK(eval1("det([[1, 2, 3]])") == "error: det takes a square matrix, got 1×3");
  CHECK(eval1("conj([[1]])") ==
        "error: conj: x must be a scalar, a vector, a quaternion or a dual quaternion, got a matrix");
}

TEST_CASE("matrices of rotations, and back", "[eval][matrix]") {
  // 90° about x: y → z, z → −y
  CHECK(eval1("matrix(rot([1, 0, 0], π/2))") == "[[1, 0, 0],\n [0, 0, -1],\n [0, 1, 0]]");
  CHECK(eval1("matrix(trans([1, 2, 3]))") == "[[1, 0, 0, 1],\n [0, 1, 0, 2],\n [0, 0, 1, 3],\n [0, 0, 0, 1]]");
  CHECK(eval1("frommatrix([[1, 0, 0], [0, -1, 0], [0, 0, -1]])") == "(0, (1, 0, 0))");  // 180° about x
  CHECK(eval1("frommatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])") == "(1, 0, 0, (1/2, 1, 3/2))");
  CHECK(eval1("frommatrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]])").rfind("error: not a rotation matrix", 0) == 0);
  CHECK(eval1("frommatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]])").rfind("error: not a rotation matrix", 0) == 0);
  CHECK(eval1("frommatrix([[1, 2], [3, 4]])") == "error: frommatrix takes a 3×3, a 4×4 or a 3×4 matrix, got 2×2");
}

TEST_CASE("strings are options, nothing else", "[eval][text]") {
  CHECK(eval1("\"ZYX\"") == "\"ZYX\"");
  CHECK(eval1("\"ZYX\" + 1") == "error: cannot add a string and a scalar");
  CHECK(eval1("euler(k, 3)") == "error: euler: seq must be a string, got a scalar");
  CHECK(eval1("fromeuler(\"ZYX\", π/2, 0, 0)") == "(1/√2, (0, 0, 1/√2))");
  // extrinsic xyz with (a, b, c) is intrinsic ZYX with (c, b, a)
  CHECK(eval1("fromeuler(\"xyz\", 0, 0, π/2)") == "(1/√2, (0, 0, 1/√2))");
  // extrinsic zyx: about the fixed z first, so a turn about z is the first angle
  CHECK(eval1("euler(rot([0, 0, 1], π/2), \"zyx\")") == "(π/2, 0, 0)");
  CHECK(eval1("euler(rot([0, 0, 1], π/2), \"XYZ\")") == "(0, 0, π/2)");
}

TEST_CASE("a scalar stands for the real quaternion in the interpolations", "[eval][slerp]") {
  // slerp(1, rot(z, π/2), 1/2) is rot(z, π/4) exactly: (cos π/8, (0, 0, sin π/8))
  CHECK(eval1("slerp(1, rot([0, 0, 1], π/2), 1/2)") == eval1("rot([0, 0, 1], π/4)"));
  CHECK(eval1("slerp(1, rot([0, 0, 1], π/2), 1/2)") == "(√(2+√2)/2, (0, 0, √(2-√2)/2))");
  CHECK(eval1("slerp(1, k, 0)") == "(1, (0, 0, 0))");
  CHECK(eval1("slerp(1, k, 1)") == "(0, (0, 0, 1))");
  CHECK(eval1("slerp([1, 0, 0], k, 1)") == "error: slerp: q0 must be a scalar or a quaternion, got a vector");
}

TEST_CASE("real powers, exp and log of quaternions", "[eval][power]") {
  // i = (cos π/2, sin π/2 x̂), so i^(1/2) turns by π/4 about x
  CHECK(eval1("i ^ 0.5") == "(1/√2, (1/√2, 0, 0))");
  CHECK(eval1("rot([0, 0, 1], π/2) ^ (1/2)") == "(√(2+√2)/2, (0, 0, √(2-√2)/2))");
  CHECK(eval1("exp(log(rot([1, 0, 0], π/3)))") == "(√3/2, (1/2, 0, 0))");
  CHECK(eval1("trans([2, 4, 6]) ^ (1/2)") == "(1, 0, 0, (1/2, 1, 3/2))");
  CHECK(eval1("log(0)") == "error: log of a scalar needs a positive argument");
}

TEST_CASE("euler at gimbal lock warns and the statement still succeeds", "[eval][euler]") {
  qc::lang::Session s;
  std::vector<std::string> diagnostics;
  auto values = eval_in(s, "euler(fromeuler(\"ZYX\", π/4, π/2, π/6), \"ZYX\")\n", &diagnostics);
  CHECK(values == std::vector<std::string>{"(π/12, π/2, 0)"});
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].rfind("1:1: warning: gimbal lock", 0) == 0);
  // away from the lock there is no warning
  values = eval_in(s, "euler(fromeuler(\"ZYX\", π/4, π/3, π/6), \"ZYX\")\n", &diagnostics);
  CHECK(values == std::vector<std::string>{"(π/4, π/3, π/6)"});
  CHECK(diagnostics.empty());
}

TEST_CASE("kinematics: a two-link planar arm from DH links", "[eval][dh]") {
  // links of length 2 and 1 turned by π/2 then -π/2: the tip at (1, 2, 0), by hand
  CHECK(eval1("F(dh(π/2, 0, 2, 0) * dh(-π/2, 0, 1, 0), [0, 0, 0])") == "(1, 0, 0, (1, 2, 0))");
  // translating by (2, 0, 0) then turning by π about z is a half turn about the vertical line
  // through (-1, 0, 0); halfway along that screw the origin is at (-1, 0, 0) + (0, 1, 0)
  CHECK(eval1("F(sclerp(trans([0, 0, 0]), rot([0, 0, 1], π) * trans([2, 0, 0]), 1/2), [0, 0, 0])") ==
        "(1, 0, 0, (-1, 1, 0))");
}

TEST_CASE("screws, and exp and log of dual quaternions", "[eval][screw]") {
  // turn by π/2 about z, then translate by (1, 0, 0): a rotation about the vertical line through
  // the fixed point p = (1/2, 1/2, 0) (R p + (1, 0, 0) = p), so the moment is p × z = (1/2, -1/2, 0)
  CHECK(eval1("screw(trans([1, 0, 0]) * rot([0, 0, 1], π/2))") ==
        "(axis: (0, 0, 1), angle: π/2, displacement: 0, moment: (1/2, -1/2, 0))");
  CHECK(eval1("log(trans([1, 0, 0]) * rot([0, 0, 1], π/2))") == "(0, (0, 0, π/4), 0, (π/8, -π/8, 0))");
  CHECK(eval1("exp(log(trans([1, 0, 0]) * rot([0, 0, 1], π/2)))") == eval1("trans([1, 0, 0]) * rot([0, 0, 1], π/2)"));
  // a pure translation by T: log is (0, 0, 0, T/2) and exp brings it back
  CHECK(eval1("log(trans([2, 4, 6]))") == "(0, 0, 0, (1, 2, 3))");
  CHECK(eval1("exp((0, 0, 0, [1, 2, 3]))") == "(1, 0, 0, (1, 2, 3))");
  CHECK(eval1("exp((1, 0, 0, [1, 0, 0]))") ==
        "error: exp takes a pure dual quaternion (0, w, 0, u), the logarithm of a screw");
  CHECK(eval1("screw(1 + 0i)") == "(axis: (1, 0, 0), angle: 0, displacement: 0, moment: (0, 0, 0))");
  CHECK(eval1("screw(trans([0, 0, 2])) + 1") == "error: cannot add a record and a scalar");
}


TEST_CASE("sclerp promotes as slerp does, and pow is x^t", "[eval][interpolation]") {
  // trans([1, 2, 3]) = (1, 0, 0, (1/2, 1, 3/2)): halfway from the identity to trans([2, 4, 6])
  CHECK(eval1("sclerp(1, trans([2, 4, 6]), 1/2)") == "(1, 0, 0, (1/2, 1, 3/2))");
  // k, then k·trans([0, 0, 2]): halfway is k·trans([0, 0, 1]) = (k, k·(1/2)k) = (k, −1/2)
  CHECK(eval1("sclerp(k, k * trans([0, 0, 2]), 1/2)") == "(0, (0, 0, 1), -1/2, 0)");
  CHECK(eval1("sclerp([1, 2, 3], k, 1/2)") ==
        "error: sclerp: q̌0 must be a scalar, a quaternion or a dual quaternion, got a vector");
  CHECK(eval1("pow(2, 10)") == "1024");
  CHECK(eval1("pow(rot([0, 0, 1], π/2), 1/2)") == eval1("rot([0, 0, 1], π/4)"));
  CHECK(eval1("pow(trans([1, 2, 3]), 2)") == eval1("trans([2, 4, 6])"));
  CHECK(eval1("pow(i, 2)") == "(-1, (0, 0, 0))");
}

TEST_CASE("an approximate operand never gives an exact result", "[eval][ball]") {
  CHECK(eval1("unit(sin(1))") == "≈1");
  CHECK(eval1("approx(1 + i)^0") == "(≈1, (≈0, ≈0, ≈0))");
  CHECK(eval1("fromrotvec(approx([0, 0, 0]))") == "(≈1, (≈0, ≈0, ≈0))");
  CHECK(eval1("unit(approx(√2)^2 - 2)") == "error: unit: 0 has no direction");
  // exact operands stay exact: 0 times a ball component is 0
  CHECK(eval1("rot([0, 0, 1], 17°)") == "(≈0.989015863361917, (0, 0, ≈0.147809411129611))");
}

TEST_CASE("frommatrix reads a matrix printed by another tool", "[eval][matrix]") {
  // rot(z, 30°) printed with 6 decimals: MᵀM − I is about 7e-7 off. Shepperd's quaternion of it,
  // made unit (by hand: w = √(1 + 2·0.866025 + 1)/2, z = 1/(4w), then divided by √(w² + z²)):
  // (0.96592581228776…, (≈0, ≈0, 0.25881909735608…)), in balls, with a warning
  qc::lang::Session s;
  std::vector<std::string> diagnostics;
  auto values = eval_in(s, "frommatrix([[0.866025, -0.5, 0], [0.5, 0.866025, 0], [0, 0, 1]])\n", &diagnostics);
  CHECK(values == std::vector<std::string>{"(≈0.965925812287767, (≈0, ≈0, ≈0.258819097356082))"});
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0] ==
        "1:1: warning: the matrix is 7e-07 away from a rotation; it is read as the rotation it approximates");
  // numpy's full precision: off by about 1e-16, no warning
  values = eval_in(s, "frommatrix([[0.8660254037844387, -0.49999999999999994, 0], "
                      "[0.49999999999999994, 0.8660254037844387, 0], [0, 0, 1]])\n",
                   &diagnostics);
  CHECK(values == std::vector<std::string>{"(≈0.965925826289068, (≈0, ≈0, ≈0.258819045102521))"});
  CHECK(diagnostics.empty());
  // Exact entries are checked as decimal ones are (the man page's rule): 1.000001 is an exact
  // number, and 1.000001² − 1 = 2.000001e-6 is within 1e-5: the rotation it approximates, the
  // identity (the antisymmetric part is 0), with the warning; 1.001² − 1 = 0.002001 is no rotation.
  values = eval_in(s, "frommatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1.000001]])\n", &diagnostics);
  CHECK(values == std::vector<std::string>{"(≈1, (≈0, ≈0, ≈0))"});
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0] ==
        "1:1: warning: the matrix is 2e-06 away from a rotation; it is read as the rotation it approximates");
  CHECK(eval1("frommatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1.001]])") ==
        "error: not a rotation matrix: MᵀM is 0.002 away from the identity (up to 1e-05 is taken as rounding)");
  // 3 decimals: 4.4e-5 off, more than the 1e-5 taken as rounding
  CHECK(eval1("frommatrix([[0.866, -0.5, 0], [0.5, 0.866, 0], [0, 0, 1]])") ==
        "error: not a rotation matrix: MᵀM is 4.4e-05 away from the identity (up to 1e-05 is taken as rounding)");
}

TEST_CASE("printing: reduced fractions, components alike, sine as sine", "[eval][print]") {
  // rot([1, 2, 3], 90°) = (1/√2, (1, 2, 3)/(√2·√14)) and √2·√14 = 2√7
  CHECK(eval1("rot([1, 2, 3], 90°)") == "(1/√2, (1/(2√7), 1/√7, 3/(2√7)))");
  CHECK(eval1("2√7/28") == "1/(2√7)");
  // ‖(1, 2, 3, 4)‖ = √30; ‖(1, 1, 1)‖ = √3 and sin 45° = 1/√2
  CHECK(eval1("unit((1, 2, 3, 4))") == "(1/√30, (2/√30, 3/√30, 4/√30))");
  CHECK(eval1("rot([1, 1, 1], 90°)") == "(1/√2, (1/√6, 1/√6, 1/√6))");
  // the third component is 3 times the first, and is written so
  CHECK(eval1("rot([1, 2, 3], 45°)") == "(√(2+√2)/2, (√(28-14√2)/28, √(28-14√2)/14, 3√(28-14√2)/28))");
  // the lecture's (cos θ/2, sin θ/2 v̂)
  CHECK(eval1("rot([1, 2, 3], 10°)") == "(cos(π/36), (sin(π/36)/√14, 2sin(π/36)/√14, 3sin(π/36)/√14))");
  CHECK(eval1("rot([1, 1, 0], 10°)") == "(cos(π/36), (sin(π/36)/√2, sin(π/36)/√2, 0))");
  CHECK(eval1("rot([0, 0, 1], 15°)") == "(cos(π/24), (0, 0, sin(π/24)))");
  CHECK(eval1("sin(5°)") == "sin(π/36)");
  CHECK(eval1("cos(85°)") == "sin(π/36)");
  // past the budget every irrational component is a decimal, zeros stay 0
  CHECK(eval1("rot([0, 0, 1], 17°)") == "(≈0.989015863361917, (0, 0, ≈0.147809411129611))");
  // an exact value equal to a rational prints as that rational
  CHECK(eval1("cos(π/90)^2 + sin(π/90)^2 - 1") == "0");
  CHECK(eval1("norm(rot([1, 0, 0], 3°))") == "1");
  CHECK(eval1("norm(rot([1, 0, 0], 1°))") == "≈1");
}

TEST_CASE("a warning is shown at the call that raised it, inside a user function's body too", "[eval][events]") {
  qc::lang::Session s;
  std::vector<std::string> diagnostics;
  auto values = eval_in(s,
                        "f(q) = 2 * euler(q, \"ZYX\")\n"
                        "[1, 2, 3] + euler(rot([0, 1, 0], π/2), \"ZYX\")\n"
                        "f(rot([0, 1, 0], π/2))\n",
                        &diagnostics);
  CHECK(values == std::vector<std::string>{"(1, (4+π)/2, 3)", "(0, π, 0)"});
  REQUIRE(diagnostics.size() == 2);
  // the euler call's column, not the statement's first
  CHECK(diagnostics[0].rfind("2:13: warning: gimbal lock: the first and third axes line up", 0) == 0);
  CHECK(diagnostics[1].rfind("1:12: warning: gimbal lock", 0) == 0);
  // raised once a statement however often: the same warning from two calls is said once
  eval_in(s, "euler(rot([0, 1, 0], π/2), \"ZYX\") + euler(rot([0, 1, 0], π/2), \"ZYX\")\n", &diagnostics);
  CHECK(diagnostics.size() == 1);
  CHECK(s.context.events.pending().empty());
}
