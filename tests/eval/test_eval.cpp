// The evaluator: literals, names, operators and promotion, tuples, built-ins, statements and
// their errors, through lang::run with a capturing Output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "capture.hpp"
#include "temp_dir.hpp"
#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"

using qc::test::eval1;
using qc::test::eval_in;

TEST_CASE("literals are exact", "[eval]") {
  CHECK(eval1("0.5") == "1/2");
  CHECK(eval1("0.1 + 0.2") == "3/10");
  CHECK(eval1(".5") == "1/2");
  CHECK(eval1("1e-3") == "1/1000");
  CHECK(eval1("3.25") == "13/4");
  CHECK(eval1("2^10") == "1024");
  CHECK(eval1("2^-2") == "1/4");
  CHECK(eval1("-1^2") == "-1");
  CHECK(eval1("2^3^2") == "512");
  CHECK(eval1("√8") == "2√2");
  CHECK(eval1("sqrt(2)*sqrt(2)") == "2");
  CHECK(eval1("90deg") == "π/2");
  CHECK(eval1("90°") == "π/2");
  CHECK(eval1("cos(60°)") == "1/2");
  CHECK(eval1("2π") == "2π");
  CHECK(eval1("3√2") == "3√2");
}

TEST_CASE("units and implicit multiplication never misparse", "[eval]") {
  CHECK(eval1("4k") == "(0, (0, 0, 4))");
  CHECK(eval1("1+2i+3j+4k") == "(1, (2, 3, 4))");
  CHECK(eval1("2(1+i)") == "(2, (2, 0, 0))");
  CHECK(eval1("i*j") == "(0, (0, 0, 1))");
  CHECK(eval1("j*i") == "(0, (0, 0, -1))");
  CHECK(eval1("i^2") == "(-1, (0, 0, 0))");
  CHECK(eval1("2ε") == "(0, (0, 0, 0), 2, 0)");
  CHECK(eval1("ε^2") == "(0, (0, 0, 0), 0, 0)");  // not (0, 0, 0, 0): that reads back as a quaternion
}

TEST_CASE("promotion follows the language's rules", "[eval]") {
  // scalar with vector meets at the quaternion
  CHECK(eval1("1 + [1, 2, 3]") == "(1, (1, 2, 3))");
  // vector with vector stays a vector under + and scaling
  CHECK(eval1("[1, 2, 3] + [1, 1, 1]") == "(2, 3, 4)");
  CHECK(eval1("2 * [1, 2, 3]") == "(2, 4, 6)");
  CHECK(eval1("[2, 4, 6] / 2") == "(1, 2, 3)");
  // vector*vector is the product of pure quaternions: (0, v)(0, u) = (−⟨v, u⟩, v × u)
  CHECK(eval1("[1, 0, 0] * [0, 1, 0]") == "(0, (0, 0, 1))");
  CHECK(eval1("[1, 2, 3] * [1, 2, 3]") == "(-14, (0, 0, 0))");
  // quaternion with dual quaternion meets at the dual quaternion
  CHECK(eval1("i + ε") == "(0, (1, 0, 0), 1, 0)");
  CHECK(eval1("(1, 0, 0, [1, 2, 3]) * 2") == "(2, 0, 0, (2, 4, 6))");
  CHECK(eval1("[1, 2, 3] × [4, 5, 6]") == "(-3, 6, -3)");
}

TEST_CASE("division is right division", "[eval]") {
  // i / j = i j⁻¹ = i (−j) = −k
  CHECK(eval1("i / j") == "(0, (0, 0, -1))");
  // (1 + i)/(1 − i) = (1 + i)(1 + i)/2 = i
  CHECK(eval1("(1 + i) / (1 - i)") == "(0, (1, 0, 0))");
  CHECK(eval1("1/0") == "error: division by zero");
  CHECK(eval1("i / 0") == "error: division by zero");
  CHECK(eval1("1 / (0, [0, 0, 0])") == "error: the zero quaternion has no inverse");
}

TEST_CASE("tuples take their meaning from their items", "[eval]") {
  CHECK(eval1("(1, 2, 3)") == "(1, 2, 3)");
  CHECK(eval1("(1, [2, 3, 4])") == "(1, (2, 3, 4))");
  CHECK(eval1("(1, 2, 3, 4)") == "(1, (2, 3, 4))");
  CHECK(eval1("(1, 0, 0, [3, 1, 0])") == "(1, 0, 0, (3, 1, 0))");
  CHECK(eval1("(1, [1, 0, 0], 2, [0, 0, 1])") == "(1, (1, 0, 0), 2, (0, 0, 1))");
  CHECK(eval1("(1 + i, 2j)") == "(1, (1, 0, 0), 0, (0, 2, 0))");
  CHECK(eval1("(rot([0, 0, 1], π), 0)") == "(0, (0, 0, 1), 0, 0)");
  CHECK(eval1("(1, 2, 3, 4, 5, 6, 7, 8)") == "(1, (2, 3, 4), 5, (6, 7, 8))");
  CHECK(eval1("(1, 2)").rfind("error: a tuple of (scalar, scalar) has no meaning: a tuple is (a, v)", 0) == 0);
  CHECK(
      eval1("(1, 2, 3, 4, 5)").rfind("error: a tuple of (scalar, scalar, scalar, scalar, scalar) has no meaning", 0) ==
      0);
  CHECK(eval1("(1, 5, 0, [1, 2, 3])").rfind("error: a tuple of (scalar, scalar, scalar, vector) has no meaning", 0) ==
        0);
  CHECK(eval1("[1, 2]") == "error: a vector [x, y, z] takes three scalars, got 2 items");
  CHECK(eval1("[1, 2, i]") == "error: a vector [x, y, z] takes three scalars, got 3 items that are not all scalars");
}

TEST_CASE("type errors name both kinds", "[eval]") {
  CHECK(eval1("[1, 0, 0] × (1 + i)") ==
        "error: × needs two vectors or pure quaternions (0, v), got a quaternion whose scalar part is not 0");
  CHECK(eval1("2 × [1, 0, 0]") == "error: × needs two vectors or pure quaternions (0, v), got a scalar");
  CHECK(eval1("sin([1, 2, 3])") == "error: sin: x must be a scalar, got a vector");
  CHECK(eval1("rot(1, 2)") == "error: rot: axis must be a vector, got a scalar");
  CHECK(eval1("[1, 0, 0] ^ 0.5") == "error: a power of a vector needs an integer exponent");
  CHECK(eval1("2 ^ [1, 2, 3]") == "error: the exponent of ^ must be a scalar or a quaternion, not a vector");
  CHECK(eval1("ε ^ i") == "error: the exponent of ^ must be a scalar, not a quaternion");
  CHECK(eval1("√i") == "error: √ takes a scalar, got a quaternion");
}

TEST_CASE("names, calls and their errors", "[eval]") {
  CHECK(eval1("foo") == "error: unknown name 'foo'");
  CHECK(eval1("pj") == "error: unknown name 'pj'; did you mean 'pi'?");
  // a letter of a formula: a value or a symbol, not a guess at a constant (the 'did you mean i')
  CHECK(eval1("a") == "error: unknown name 'a'; give a a value first (a = 2), or declare it: sym a");
  CHECK(eval1("2*v̂") == "error: unknown name 'v̂'; give v̂ a value first (v̂ = 2), or declare it: sym v̂");
  CHECK(eval1("sym a\na + 1") == "a + 1");
  CHECK(eval1("cso(1)") == "error: unknown function 'cso'; did you mean 'cos'?");
  CHECK(eval1("rot([0, 0, 1])") == "error: rot takes 2 arguments: rot(axis, θ); got 1");
  CHECK(eval1("cos") == "error: 'cos' is a function; call it as cos(…)");
  CHECK(eval1("ans") == "error: 'ans' has no value yet: no expression has been evaluated");
  CHECK(eval1("rot([0, 0, 0], 1)") == "error: the rotation axis is the zero vector");
  CHECK(eval1("i = 3") == "error: cannot use the constant 'i' as a variable");
  // a built-in's name may name a variable; before '(' it still calls the built-in
  CHECK(eval1("cos = 3; cos + cos(0)") == "4");
  CHECK(eval1("cos(x) = 3") ==
        "error: cannot define the built-in function 'cos' again; name the function otherwise (mycos)");
  CHECK(eval1("q = 1 + i; q (2)") ==
        "error: 'q' is not a function; a name before '(' is a call, so write q*(…) for a product");
}

TEST_CASE("statements: assignment, ans, functions, recovery", "[eval]") {
  qc::lang::Session s;
  std::vector<std::string> errors;
  auto values = eval_in(s, "x = 2\nx*3\nans + 1\n1/0\ny = x^2; y\n", &errors);
  CHECK(values == std::vector<std::string>{"6", "7", "4"});
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "4:3: error: division by zero");
  // a failed statement changes nothing
  values = eval_in(s, "x = 1/0\nx", &errors);
  CHECK(values == std::vector<std::string>{"2"});

  values = eval_in(s, "q = rot([0, 0, 1], π/2)\nf(p) = q*p*inv(q)\nf([1, 0, 0])\nf(i)\n", &errors);
  CHECK(errors.empty());
  CHECK(values == std::vector<std::string>{"(0, (0, 1, 0))", "(0, (0, 1, 0))"});
  // a function sees its parameter, not a variable of the same name
  values = eval_in(s, "p = 100\ng(p) = p + 1\ng(1)\n", &errors);
  CHECK(values == std::vector<std::string>{"2"});
  // arity and recursion are bounded with messages
  eval_in(s, "g(1, 2)", &errors);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "1:1: error: g takes 1 argument, got 2");
  // the error, then "called here" for the two innermost calls and the outermost one (in line 2)
  eval_in(s, "h(x) = h(x) + 1\nh(1)\n", &errors);
  REQUIRE(errors.size() == 4);
  CHECK(errors[0] == "1:8: error: in h(x): calls nested too deeply (limit 100)");
  CHECK(errors[1] == "1:8: note: called here");
  CHECK(errors[2] == "1:8: note: called here");
  CHECK(errors[3] == "2:1: note: called here");
}

TEST_CASE("commands change settings and report bad arguments", "[eval]") {
  qc::lang::Session s;
  std::vector<std::string> errors;
  auto values = eval_in(s, ":notation sum\n-1/2 + 1/√2 i + 1/2 j\n:notation pair\nk\n", &errors);
  CHECK(errors.empty());
  CHECK(values == std::vector<std::string>{"-1/2 + 1/√2 i + 1/2 j", "(0, (0, 0, 1))"});
  values = eval_in(s, ":mode approx\n1/3\n:digits 5\n2/3\n:mode exact\n1/3\n", &errors);
  CHECK(values == std::vector<std::string>{"0.333333333333333", "0.66667", "1/3"});
  eval_in(s, ":digits many\n:mode fast\n:nope\n", &errors);
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] == "1:9: error: the number of digits must be a whole number from 1 to 1000");
  CHECK(errors[1] == "2:7: error: 'fast' is not one of the choices: usage: :mode exact|approx");
  CHECK(errors[2].rfind("3:2: error: unknown command ':nope'; the commands are :help, :quit", 0) == 0);
  values = eval_in(s, ":rationalize on\ncos(π/4)\n", &errors);
  CHECK(values == std::vector<std::string>{"√2/2"});
}

TEST_CASE("approximate values are marked and rounding noise is not shown", "[eval]") {
  CHECK(eval1("cos(1)") == "≈0.54030230586814");
  CHECK(eval1("approx(1/3)") == "≈0.333333333333333");
  qc::lang::Session s;
  s.settings.approximate = true;
  // q x q⁻¹ in doubles leaves ~1e-17 where 0 belongs; it prints as 0
  auto values = eval_in(s, "R(rot([0, 0, 1], π/2), [1, 0, 0])");
  CHECK(values == std::vector<std::string>{"(0, 1, 0)"});
}

TEST_CASE("every built-in's :help example prints its stated result", "[eval][help]") {
  // draw's and drawpath's examples write rotation.svg and slerp.svg where they run: here, a scratch
  // directory
  qc::test::TempDir scratch;
  const qc::test::InDirectory in_scratch(scratch.path());
  for (const auto& b : qc::lang::builtins()) {
    INFO(b.name);
    CHECK(eval1(std::string(b.example)) == std::string(b.result));
    CHECK_FALSE(qc::lang::help_text(b.name).empty());
  }
  CHECK(std::filesystem::is_regular_file(scratch.path() + "/rotation.svg"));
  CHECK(std::filesystem::is_regular_file(scratch.path() + "/slerp.svg"));
  CHECK(qc::lang::help_text("nonsense").empty());
  CHECK(qc::lang::help_text("").find("Topics") != std::string::npos);
}

TEST_CASE("comparisons print true or false, and compare only what promotion can bring together", "[eval][compare]") {
  CHECK(eval1("1/2 == 0.5") == "true");             // both exact: 0.5 is read as 1/2
  CHECK(eval1("√2 * √2 == 2") == "true");
  CHECK(eval1("sin(π/6) != 1/2") == "false");
  CHECK(eval1("(1, 0, 0, [3, 1, 0]) == point([3, 1, 0])") == "true");
  CHECK(eval1("k == (k, 0)") == "true");            // a quaternion is the dual quaternion (q, 0)
  CHECK(eval1("[[1, 0], [0, 1]] == [[1, 0], [0, 1]]") == "true");
  CHECK(eval1("[[1, 0], [0, 1]] == [[1, 0, 0], [0, 1, 0]]") == "false");
  CHECK(eval1("(1 == 1) == (2 == 2)") == "true");
  CHECK(eval1("\"ZYX\" == \"ZYX\"") == "true");
  CHECK(eval1("\"ZYX\" == 1") == "error: cannot compare a string and a scalar");
  CHECK(eval1("[[1]] == 1") == "error: cannot compare a matrix and a scalar");
  CHECK(eval1("(1 == 1) == 1") == "error: cannot compare a truth value and a scalar");
  CHECK(eval1("(1 == 1) + 1") == "error: cannot add a truth value and a scalar");
  CHECK(eval1("-1 ~= 1") == "true");
  CHECK(eval1("trans([1, 2, 3]) ~= -trans([1, 2, 3])") == "true");
  CHECK(eval1("[1, 0, 0] ~= [1, 0, 0]") ==
        "error: ~= compares rotations (quaternions or dual quaternions), got a vector and a vector");
  CHECK(eval1("a == b == c") == "error: comparisons do not chain: '==' after '==' needs parentheses");
}

TEST_CASE("components by name: v.x, q.w, record fields", "[eval][member]") {
  CHECK(eval1("[4, 5, 6].z") == "6");
  CHECK(eval1("(1, (2, 3, 4)).x") == "2");
  CHECK(eval1("(1 + 2i + 3j + 4k).w") == "1");
  CHECK(eval1("√[4, 9, 16].y") == "3");      // the component binds tighter than √
  CHECK(eval1("[90, 0, 0].x°") == "π/2");    // and tighter than °
  CHECK(eval1("screw(trans([0, 0, 2])).angle") == "0");
  CHECK(eval1("screw(trans([0, 0, 2])).pitch") ==
        "error: this record has the fields axis, angle, displacement, moment, not 'pitch'");
  CHECK(eval1("(1 + i).v") == "error: a quaternion (w, x, y, z) has the components w, x, y and z, not 'v'");
  CHECK(eval1("trans([1, 2, 3]).x") ==
        "error: a dual quaternion has no component 'x': take real(q̌).x or dual(q̌).x");
  CHECK(eval1("2.5.x") == "error: malformed number '2.5.x'");
  CHECK(eval1("x = 3; x.x") == "error: '.x' takes a vector, a quaternion or a record, got a scalar");
}

TEST_CASE("an error in a user function's body names the call, and a note points at it", "[eval]") {
  qc::lang::Session s;
  std::vector<std::string> errors;
  eval_in(s, "f(x, y) = x/y\ng(t) = 2 * f(t, 0)\ng(7)\n", &errors);
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] == "1:13: error: in f(t, 0): division by zero");
  CHECK(errors[1] == "2:12: note: called here");
  CHECK(errors[2] == "3:1: note: called here");
}

TEST_CASE("° takes a vector of angles, (a, 0) is a quaternion, × and dot take pure quaternions", "[eval]") {
  CHECK(eval1("[180, -90, 30]°") == "(π, -π/2, π/6)");
  CHECK(eval1("i°") == "error: ° takes a scalar angle or a vector of angles, got a quaternion");
  CHECK(eval1("(0, 0)") == "(0, (0, 0, 0))");
  CHECK(
      eval1("(2, 1)") ==
      "error: a tuple of (scalar, scalar) has no meaning: a tuple is (a, v) with a scalar and a vector (0 for the zero "
      "vector), (x, y, z), (w, x, y, z), (a, v, aε, vε), (q, qε) with two quaternions, or eight scalars");
  CHECK(eval1("k × i") == "(0, (0, 1, 0))");
  CHECK(eval1("cross(j, k)") == "(0, (1, 0, 0))");
  CHECK(eval1("[0, 1, 0] × [0, 0, 1]") == "(1, 0, 0)");  // vectors stay vectors
  CHECK(eval1("dot(j, [0, 5, 0])") == "5");
}

TEST_CASE(":help functions lists every built-in once, under its library's title", "[eval][help]") {
  std::string text = qc::lang::help_text("functions");
  for (const auto& b : qc::lang::builtins()) {
    INFO(b.name);
    std::string line = "\n  " + b.signature + " ";
    REQUIRE(text.find(line) != std::string::npos);
    CHECK(text.find(line, text.find(line) + 1) == std::string::npos);
    // under its own title: the last title before its line is its library's
    std::size_t title = text.rfind(":\n", text.find(line));
    std::size_t start = text.rfind('\n', title);
    start = start == std::string::npos ? 0 : start + 1;
    CHECK(text.substr(start, title - start) == b.library);
  }
  CHECK(text.find("Rotations:\n  rot(axis, θ)") != std::string::npos);
  CHECK(text.find("  mdh(α, a, θ, d)") != std::string::npos);
}

TEST_CASE("a built-in's declaration states its parameters once, the evaluator checks them", "[eval][signature]") {
  using qc::lang::BuiltinRow;
  auto declared = [](std::string_view d) { return qc::lang::declare(BuiltinRow{d, "", "", "", "", nullptr}, "T"); };
  qc::lang::Builtin rot = declared("rot(axis: vector, θ: scalar)");
  CHECK(rot.name == "rot");
  CHECK(rot.signature == "rot(axis, θ)");
  CHECK(rot.min_args == 2);
  CHECK(rot.max_args == 2);
  CHECK(qc::lang::kinds_text(rot.params[1].accepts) == "a scalar");
  qc::lang::Builtin f = declared("f(x: rotation, n?: scalar|vector, m?: dual)");
  CHECK(f.min_args == 1);
  CHECK(f.max_args == 3);
  CHECK(qc::lang::kinds_text(f.params[0].accepts) == "a scalar or a quaternion");
  CHECK(qc::lang::kinds_text(f.params[2].accepts) == "a dual quaternion");
  qc::lang::Builtin g = declared("g(x: algebraic, more...: any)");
  CHECK(g.min_args == 1);
  CHECK(g.max_args == qc::lang::Builtin::k_unbounded);
  CHECK(g.signature == "g(x, more, …)");
  CHECK(&g.parameter(7) == &g.params[1]);
  CHECK(qc::lang::kinds_text(g.params[0].accepts) == "a scalar, a vector, a quaternion or a dual quaternion");
  CHECK_THROWS_WITH(declared("h(x)"), "built-in declaration 'h(x)': parameter 'x' has no kinds");
  CHECK_THROWS_WITH(declared("h(x: number)"), "built-in declaration 'h(x: number)': unknown kind 'number'");
  CHECK_THROWS_WITH(declared("h(x?: scalar, y: scalar)"),
                    "built-in declaration 'h(x?: scalar, y: scalar)': a required parameter follows an optional one");
  CHECK_THROWS_WITH(declared("h(x...: scalar, y?: scalar)"),
                    "built-in declaration 'h(x...: scalar, y?: scalar)': a parameter follows the variadic one");
  CHECK_THROWS_WITH(declared("h"), "built-in declaration 'h': not of the form name(params)");
  CHECK_NOTHROW(qc::lang::builtins());

  // the checks, at the argument that is wrong
  qc::lang::Session s;
  std::vector<std::string> errors;
  eval_in(s, "rot([0, 0, 1], [1, 2, 3])\nslerp(1, k, i)\nsin()\nsquad(1, 1, 1)\n", &errors);
  REQUIRE(errors.size() == 4);
  CHECK(errors[0] == "1:16: error: rot: θ must be a scalar, got a vector");
  CHECK(errors[1] == "2:13: error: slerp: t must be a scalar, got a quaternion");
  CHECK(errors[2] == "3:1: error: sin takes 1 argument: sin(x); got 0");
  CHECK(errors[3] == "4:1: error: squad takes 5 arguments: squad(q0, q1, s0, s1, t); got 3");
}

TEST_CASE(":angles deg marks angles to print in degrees, the values stay radians", "[eval][angles]") {
  qc::lang::Session s;
  std::vector<std::string> errors;
  auto values = eval_in(s,
                        ":angles deg\ne = euler(fromeuler(\"zyx\", 10°, -20°, 30°), \"zyx\")\ne\ne.y\ne.y / deg\n"
                        "e == [10°, -20°, 30°]\nscrew(trans([0, 0, 1]) * rot([0, 0, 1], 120°))\n:vars\n"
                        ":angles rad\ne\nangle(rot([1, 0, 0], 3°))\n",
                        &errors);
  CHECK(errors.empty());
  CHECK(values == std::vector<std::string>{"(10°, -20°, 30°)", "-20°", "-20", "true",
                                           "(axis: (0, 0, 1), angle: 120°, displacement: 1, moment: (0, 0, 0))",
                                           "e = (10°, -20°, 30°)", "(10°, -20°, 30°)", "π/60"});
}

TEST_CASE(":help NAME keeps a matrix example's rows aligned, :help constants is aligned with spaces", "[eval][help]") {
  CHECK(qc::lang::help_text("matrix").find("  example:    matrix(rot([0, 0, 1], π/2))\n"
                                           "              [[0, -1, 0],\n"
                                           "               [1, 0, 0],\n"
                                           "               [0, 0, 1]]\n") != std::string::npos);
  std::string constants = qc::lang::help_text("constants");
  CHECK(constants.find('\t') == std::string::npos);
  CHECK(constants.find("  pi   π, exact\n") == 0);
  CHECK(constants.find("\n  ans  the value of the last expression\n") != std::string::npos);
}

TEST_CASE(":help in --format ascii is ASCII only, every topic, with no character left unspelt", "[eval][help]") {
  std::vector<std::string> topics{"", "syntax", "types", "conventions", "functions", "constants", "commands", "ans"};
  for (const auto& b : qc::lang::builtins()) topics.emplace_back(b.name);
  for (const auto& c : qc::lang::constants()) topics.emplace_back(c.name);
  for (const auto& c : qc::lang::commands()) topics.emplace_back(c.name);
  for (const std::string& t : topics) {
    INFO(":help " << t);
    std::string unicode = qc::lang::help_text(t), ascii = qc::lang::help_text(t, true);
    REQUIRE(!ascii.empty());
    CHECK(std::all_of(ascii.begin(), ascii.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
    CHECK(std::count(ascii.begin(), ascii.end(), '?') == std::count(unicode.begin(), unicode.end(), '?'));
  }
  CHECK(qc::lang::help_text("rot", true) ==
        "rot(axis, theta) - the unit quaternion rotating by theta about axis (normalised)\n"
        "  arguments:  axis, a vector; theta, a scalar\n"
        "  definition: q = (cos(theta/2), sin(theta/2) vhat)\n"
        "  example:    rot([0, 0, 1], pi/2)\n"
        "              (1/sqrt(2), (0, 0, 1/sqrt(2)))\n");
  // the columns of a table stay aligned after spelling: rot's summary starts where re's does
  std::string functions = qc::lang::help_text("functions", true);
  auto column = [&](const std::string& head) {
    std::size_t line = functions.find("\n  " + head);
    return functions.find_first_not_of(' ', functions.find(' ', line + 3 + head.size())) - line;
  };
  CHECK(column("rot(axis, theta)") == column("re(q)"));
}

TEST_CASE("every built-in given every kind of argument fails cleanly or gives a value", "[eval][robust]") {
  // Each built-in with all its arguments of one kind, at its smallest and largest arity and one
  // past it: a value or an error for each statement, never a signal or an escaped exception, and
  // the statement after them all still runs.
  const char* samples[] = {"1",           "approx(2)",   "[1, 2, 3]",           "i",       "trans([1, 2, 3])",
                           "[[1, 0], [0, 1]]", "\"ZYX\"", "screw(trans([0, 0, 1]))", "1 == 1"};
  std::string program;
  int statements = 0;
  for (const qc::lang::Builtin& b : qc::lang::builtins()) {
    int most = std::min(b.max_args, b.min_args + 3);  // a variadic built-in: a few more than the least
    for (int n : {b.min_args, most, most + 1}) {
      for (const char* s : samples) {
        std::string call = std::string(b.name) + "(";
        for (int k = 0; k < n; ++k) call += (k ? ", " : "") + std::string(s);
        program += call + ")\n";
        ++statements;
      }
    }
  }
  program += "7\n";
  qc::lang::Session session;
  std::vector<std::string> errors;
  auto values = eval_in(session, program, &errors);
  REQUIRE_FALSE(values.empty());
  CHECK(values.back() == "7");
  CHECK(static_cast<int>(values.size() + errors.size()) >= statements + 1);
  for (const std::string& e : errors) {
    INFO(e);
    CHECK(e.find("internal error") == std::string::npos);
  }
}
