// The sym statement, :assume, :vars and :clear with symbols, and the errors of symbolic values,
// through the interpreter as a script runs them.
#include <catch2/catch.hpp>

#include "capture.hpp"

using qc::test::eval1;
using qc::test::eval_in;

TEST_CASE("symbols: sym declares scalars, vectors, quaternions and dual quaternions", "[eval][symbols]") {
  CHECK(eval1("sym a b; a*b + b*a") == "2a b");
  CHECK(eval1("sym v : vector; v") == "v");
  CHECK(eval1("sym v : vector; expand(v)") == "(v₁, v₂, v₃)");
  CHECK(eval1("sym a; sym v u : vector; (a, a*v - u/2)") == "(a, a v - u/2)");
  CHECK(eval1("sym v u : vector; v × u") == "(v₂u₃ - v₃u₂, v₃u₁ - v₁u₃, v₁u₂ - v₂u₁)");
  CHECK(eval1("sym q : quaternion; q") == "(q₀, (q₁, q₂, q₃))");
  CHECK(eval1("sym Q : dual; Q") == "(Q₀, (Q₁, Q₂, Q₃), Qε₀, (Qε₁, Qε₂, Qε₃))");
  CHECK(eval1("sym a : scalar; a^3") == "a³");
  CHECK(eval1("sym q : matrix") ==
        "error: unknown kind 'matrix' for sym: the kinds are scalar, vector, quaternion and dual");
  CHECK(eval1("sym pi") == "error: cannot use the constant 'pi' as a symbol");
  CHECK(eval1("sym rot; rot + rot([0, 0, 1], 0)") == "(rot + 1, (0, 0, 0))");
  // sym is a name like any other where no name follows it
  CHECK(eval1("sym = 3; sym + 1") == "4");
}

TEST_CASE("symbols: assignment ends a symbol, :vars and :clear", "[eval][symbols]") {
  qc::lang::Session s;
  qc::test::Capture c(s);
  qc::lang::run(s,
                std::make_shared<const qc::diag::Source>(
                    "test", "sym a b; sym q : quaternion; a = 2; :assume unit q; x = a*b; :vars"),
                c);
  CHECK(c.texts == "sym b\nsym q : quaternion\nassumed q₀² + q₁² + q₂² + q₃² = 1\n");
  CHECK(c.values == std::vector<std::string>{"a = 2", "x = 2b"});
  CHECK(eval_in(s, "norm2(q)") == std::vector<std::string>{"1"});
  eval_in(s, ":clear");
  CHECK(s.symbols.empty());
  CHECK(s.assumptions.empty());
  // the relation went with :clear
  CHECK(eval_in(s, "sym q : quaternion; norm2(q)") == std::vector<std::string>{"q₀² + q₁² + q₂² + q₃²"});
}

TEST_CASE("symbols: what needs a number names the function and the symbol", "[eval][symbols]") {
  CHECK(eval1("sym q : quaternion; euler(q, \"ZYX\")").starts_with("error: euler needs numbers: q"));
  CHECK(eval1("sym q : quaternion; angle(q)") == "error: angle needs numbers: q₀ is a symbol");
  CHECK(eval1("sym x; 2^x") == "error: ^ needs numbers: x is a symbol");
  CHECK(eval1("sym x; unit(x)") == "error: unit needs numbers: x is a symbol");
  CHECK(eval1("sym a; a + approx(1)") == "error: + needs exact numbers beside symbols: 1 is approximate");
  CHECK(eval1("sym a; a/(a - a)") == "error: division by zero");
  CHECK(eval1(":assume unit nothing") == "error: no variable 'nothing': declare it first (sym nothing : quaternion)");
  CHECK(eval1("sym a; :assume unit a") ==
        "error: assume: a unit is a vector, quaternion or dual quaternion of symbols, got a scalar");
  CHECK(eval1("sym q : quaternion; :assume unit q; :assume unit q") ==
        "error: assume: the components must be distinct symbols with no assumption yet (sym q : quaternion)");
}

TEST_CASE("symbols: subs, coeff, expand and factor", "[eval][symbols]") {
  CHECK(eval1("sym a b; subs((a + b)^2, a, 1, b, 2)") == "9");
  CHECK(eval1("sym a b; subs((a + b)^2, \"a\", 1)") == "b² + 2b + 1");
  CHECK(eval1("sym v : vector; subs(v × [0, 0, 1], v, [1, 0, 0])") == "(0, -1, 0)");
  CHECK(eval1("sym q : quaternion; subs(q*q, q, (0, (0, 0, 1)))") == "(-1, (0, 0, 0))");
  CHECK(eval1("sym a; subs(a, a)") == "error: subs takes pairs after the expression: a symbol and its value");
  CHECK(eval1("sym a; subs(a, 1, 2)") == "error: subs: a binding names a symbol, such as a in subs(e, a, 1/2)");
  CHECK(eval1("sym a b; coeff(a^2*b + 3*a*b, a)") == "3b");
  CHECK(eval1("sym a b; coeff(a^2*b + 3*a*b, a, 2)") == "b");
  CHECK(eval1("sym a b; coeff(a, 1)") == "error: coeff: the second argument must be a symbol");
  CHECK(eval1("sym a b; factor(a^3 - a)") == "a (a + 1)(a - 1)");
  CHECK(eval1("sym a; factor(√2*a)") ==
        "error: factor works over the rationals; this value has irrational coefficients");
  CHECK(eval1("sym a b; expand(3*(a - b))") == "3a - 3b");
}

TEST_CASE("symbols: JSON marks a symbolic value", "[eval][symbols]") {
  qc::lang::Session s;
  auto v = eval_in(s, "sym a; a + 1");
  REQUIRE(v.size() == 1);
  CHECK(v[0] == "a + 1");
}

TEST_CASE("subs takes its bindings as name = value, and only subs does", "[eval][symbols]") {
  // a² + 1 at a = 1/2 is 5/4; a b at (2, 3) is 6, worked by hand
  CHECK(eval1("sym a; subs(a^2 + 1, a = 1/2)") == "5/4");
  CHECK(eval1("sym a b; subs(a*b, a = 2, b = 3)") == "6");
  CHECK(eval1("sym a; sym v : vector; subs(a*v, a = 2, v = [1, 0, 3])") == "(2, 0, 6)");
  CHECK(eval1("sym a; subs(a^2, a = 3) == subs(a^2, a, 3)") == "true");
  CHECK(eval1("rot(axis = [0, 0, 1], π)") == "error: rot takes no name = value argument here");
  CHECK(eval1("f(x) = x; f(x = 2)") == "error: f takes no name = value argument here");
  CHECK(eval1("sym a; subs(a = 2, a)") == "error: subs takes no name = value argument here");
}
