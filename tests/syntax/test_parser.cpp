// The parser on valid input: every rule, precedence and associativity through the dump, implicit
// multiplication, statements and their separators, and the spans and fields the evaluator reads.
#include <catch2/catch.hpp>

#include "syntax_test.hpp"

using qc::diag::Source;
using qc::diag::Span;
using qc::lang::parse;
using qc::lang::ParseResult;
using qc::test::dump_all;

namespace lang = qc::lang;

TEST_CASE("parser: the examples of the brief", "[parser]") {
  CHECK(dump_all("-1^2") == "(neg (^ 1 2))");
  CHECK(dump_all("2i") == "(* 2 i)");
  CHECK(dump_all("(a,v)*(b,u)") == "(* (tuple a v) (tuple b u))");
  CHECK(dump_all("rot([0,0,1], 90°)") == "(call rot (bracket 0 0 1) (deg 90))");
}

TEST_CASE("parser: literals and names", "[parser]") {
  CHECK(dump_all("3.25") == "3.25");
  CHECK(dump_all(".5") == ".5");
  CHECK(dump_all("1e-3") == "1e-3");
  CHECK(dump_all("π") == "π");
  CHECK(dump_all("ans") == "ans");
}

TEST_CASE("parser: sums are left-associative", "[parser]") {
  CHECK(dump_all("1 - 2 + 3") == "(+ (- 1 2) 3)");
  CHECK(dump_all("a - b - c") == "(- (- a b) c)");
}

TEST_CASE("parser: '*', '·', '/' and '×' share one level, left-associative, above '+'", "[parser]") {
  CHECK(dump_all("a / b * c") == "(* (/ a b) c)");
  CHECK(dump_all("a × b × c") == "(× (× a b) c)");
  CHECK(dump_all("a · b / c") == "(/ (* a b) c)");
  CHECK(dump_all("1 + 2 * 3") == "(+ 1 (* 2 3))");
  CHECK(dump_all("1 * 2 - 3 × 4") == "(- (* 1 2) (× 3 4))");
}

TEST_CASE("parser: a sign binds looser than '^' and tighter than '*'", "[parser]") {
  CHECK(dump_all("-1^2") == "(neg (^ 1 2))");
  CHECK(dump_all("-x*y") == "(* (neg x) y)");
  CHECK(dump_all("2*-3") == "(* 2 (neg 3))");
  CHECK(dump_all("1 - -1") == "(- 1 (neg 1))");
  CHECK(dump_all("--x") == "(neg (neg x))");
  CHECK(dump_all("+x") == "(plus x)");
}

TEST_CASE("parser: '^' is right-associative and its exponent may be signed", "[parser]") {
  CHECK(dump_all("2^3^2") == "(^ 2 (^ 3 2))");
  CHECK(dump_all("2^-1") == "(^ 2 (neg 1))");
  CHECK(dump_all("2^-1^2") == "(^ 2 (neg (^ 1 2)))");
  CHECK(dump_all("(2^3)^2") == "(^ (^ 2 3) 2)");
  CHECK(dump_all("2^3*4") == "(* (^ 2 3) 4)");
}

TEST_CASE("parser: '°' is postfix, tighter than '^' and signs", "[parser]") {
  CHECK(dump_all("90°") == "(deg 90)");
  CHECK(dump_all("x°°") == "(deg (deg x))");
  CHECK(dump_all("45°^2") == "(^ (deg 45) 2)");
  CHECK(dump_all("2^90°") == "(^ 2 (deg 90))");
  CHECK(dump_all("-90°") == "(neg (deg 90))");
}

TEST_CASE("parser: '√' is prefix and applies to one primary", "[parser]") {
  CHECK(dump_all("√2") == "(sqrt 2)");
  CHECK(dump_all("√√16") == "(sqrt (sqrt 16))");
  CHECK(dump_all("√(2+√2)") == "(sqrt (+ 2 (sqrt 2)))");
  CHECK(dump_all("√2^2") == "(^ (sqrt 2) 2)");
  CHECK(dump_all("√2°") == "(deg (sqrt 2))");
  CHECK(dump_all("√f(x)") == "(sqrt (call f x))");
  CHECK(dump_all("-√2") == "(neg (sqrt 2))");
}

TEST_CASE("parser: calls", "[parser]") {
  CHECK(dump_all("f()") == "(call f)");
  CHECK(dump_all("f(x)") == "(call f x)");
  CHECK(dump_all("f (x, y+1)") == "(call f x (+ y 1))");
  CHECK(dump_all("conj(q)*q") == "(* (call conj q) q)");
  CHECK(dump_all("f(g(x))") == "(call f (call g x))");
}

TEST_CASE("parser: parentheses group one expression, tuples have two or more", "[parser]") {
  CHECK(dump_all("(x)") == "x");
  CHECK(dump_all("((1 + 2))") == "(+ 1 2)");
  CHECK(dump_all("(1 + 2) * 3") == "(* (+ 1 2) 3)");
  CHECK(dump_all("(a, v)") == "(tuple a v)");
  CHECK(dump_all("(a, v, b, u)") == "(tuple a v b u)");
  CHECK(dump_all("(1, (2, 3))") == "(tuple 1 (tuple 2 3))");
}

TEST_CASE("parser: brackets hold one or more items and nest", "[parser]") {
  CHECK(dump_all("[1]") == "(bracket 1)");
  CHECK(dump_all("[1/2, 0, 1/2]") == "(bracket (/ 1 2) 0 (/ 1 2))");
  CHECK(dump_all("[[1,0],[0,1]]") == "(bracket (bracket 1 0) (bracket 0 1))");
  CHECK(dump_all("(1, [0, 0, 0])") == "(tuple 1 (bracket 0 0 0))");
}

TEST_CASE("parser: the document's two examples", "[parser]") {
  CHECK(dump_all("q = (1/√2, [1/2, 0, 1/2]); q*(0, [1, 0, 0])*conj(q)") ==
        "(= q (tuple (/ 1 (sqrt 2)) (bracket (/ 1 2) 0 (/ 1 2)))) "
        "(* (* q (tuple 0 (bracket 1 0 0))) (call conj q))");
  CHECK(dump_all("t = (1, 0, 0, [0, 2, 4]/2)") == "(= t (tuple 1 0 0 (/ (bracket 0 2 4) 2)))");
}

TEST_CASE("parser: implicit multiplication after a number literal", "[parser][implicit]") {
  CHECK(dump_all("2i") == "(* 2 i)");
  CHECK(dump_all("2 i") == "(* 2 i)");
  CHECK(dump_all("2π") == "(* 2 π)");
  CHECK(dump_all("2ε") == "(* 2 ε)");
  CHECK(dump_all("3√2") == "(* 3 (sqrt 2))");
  CHECK(dump_all("2(1+i)") == "(* 2 (+ 1 i))");
  CHECK(dump_all("2 (3)") == "(* 2 3)");
  CHECK(dump_all("90deg") == "(* 90 deg)");
  CHECK(dump_all("4k") == "(* 4 k)");
  CHECK(dump_all("2eps") == "(* 2 eps)");
  CHECK(dump_all("2 sin(x)") == "(* 2 (call sin x))");
  CHECK(dump_all("1e3 k") == "(* 1e3 k)");
}

TEST_CASE("parser: implicit multiplication sits at the level of '*' and '/'", "[parser][implicit]") {
  CHECK(dump_all("1/2 j") == "(* (/ 1 2) j)");
  CHECK(dump_all("1/√2 i") == "(* (/ 1 (sqrt 2)) i)");
  CHECK(dump_all("-1/2 + 1/√2 i + 1/2 j") == "(+ (+ (/ (neg 1) 2) (* (/ 1 (sqrt 2)) i)) (* (/ 1 2) j))");
  CHECK(dump_all("1+2i+3j+4k") == "(+ (+ (+ 1 (* 2 i)) (* 3 j)) (* 4 k))");
  CHECK(dump_all("-2i") == "(* (neg 2) i)");
  CHECK(dump_all("2i^2") == "(* 2 (^ i 2))");
  CHECK(dump_all("2^3i") == "(* (^ 2 3) i)");
  CHECK(dump_all("a × 2i") == "(* (× a 2) i)");
  CHECK(dump_all("2i°") == "(* 2 (deg i))");
}

TEST_CASE("parser: the implicit flag tells juxtaposition from '*'", "[parser][implicit]") {
  const Source source("t", "2i; 2*i; 2·i");
  const ParseResult result = parse(source);
  REQUIRE(result.statements.size() == 3);
  const auto binary = [&](std::size_t n) -> const lang::Binary& {
    return std::get<lang::Binary>(std::get<lang::ExprStmt>(result.statements[n].node).expr->node);
  };
  CHECK(binary(0).implicit);
  CHECK(binary(0).op == lang::BinaryOp::mul);
  CHECK_FALSE(binary(1).implicit);
  CHECK_FALSE(binary(2).implicit);
  CHECK(binary(2).op == lang::BinaryOp::mul);
}

TEST_CASE("parser: implicit multiplication after an operand, before a name or an opener", "[parser][implicit]") {
  CHECK(dump_all("2 3") == "(error \"expected an operator or end of statement, found number '3'\")");
  CHECK(dump_all("x y") == "(* x y)");  // the lecture's q x q⁻¹
  CHECK(dump_all("θ α") == "(* θ α)");
  CHECK(dump_all("x 2") == "(error \"expected an operator or end of statement, found number '2'\")");
  CHECK(dump_all("(1)2") == "(error \"expected an operator or end of statement, found number '2'\")");
  CHECK(dump_all("x² y") == "(* (^ x 2) y)");
  CHECK(dump_all("x [1]") == "(error \"expected an operator or end of statement, found '['\")");  // left to indexing
  CHECK(dump_all("x (1)") == "(call x 1)");  // a name before '(' is a call, as ever
  // the lecture's juxtapositions
  CHECK(dump_all("(a, v)(b, u)") == "(* (tuple a v) (tuple b u))");
  CHECK(dump_all("sin(θ/2) v") == "(* (call sin (/ θ 2)) v)");
  CHECK(dump_all("[1, 2, 3] [4, 5, 6]") == "(* (bracket 1 2 3) (bracket 4 5 6))");
  CHECK(dump_all("⟨v, u⟩ w") == "(* (call dot v u) w)");
  CHECK(dump_all("‖p‖‖q‖") == "(* (call norm p) (call norm q))");
  CHECK(dump_all("‖(p)‖q‖‖") == "(error \"expected an expression, found end of input\")");
  CHECK(dump_all("‖(‖p‖)‖") == "(call norm (call norm p))");
  CHECK(dump_all("(1)\n(2)") == "1 2");
  CHECK(dump_all("2i j") == "(* (* 2 i) j)");
  CHECK(dump_all("2°i") == "(error \"expected an operator or end of statement, found name 'i'\")");
  CHECK(dump_all("2 [1]") == "(error \"expected an operator or end of statement, found '['\")");
  CHECK(dump_all("π 2") == "(error \"expected an operator or end of statement, found number '2'\")");
}

TEST_CASE("parser: no implicit multiplication across a line break", "[parser][implicit]") {
  CHECK(dump_all("2\ni") == "2 i");
  CHECK(dump_all("(2\ni)") == "(error \"expected ')' to close '(' at 1:1, found name 'i'\")");
  CHECK(dump_all("2 # two\ni") == "2 i");
}

TEST_CASE("parser: statements are separated by semicolons and newlines", "[parser][statement]") {
  CHECK(dump_all("1; 2\n3") == "1 2 3");
  CHECK(dump_all("") == "");
  CHECK(dump_all("\n\n;;\n") == "");
  CHECK(dump_all(";;1;;\n\n2;") == "1 2");
  CHECK(dump_all("1\r\n2\r\n") == "1 2");
  CHECK(parse(Source("t", "1;;2\n\n")).statements.size() == 2);
}

TEST_CASE("parser: comments run to the end of the line", "[parser][statement]") {
  CHECK(dump_all("# a note\n1 + 2 # three\n# end") == "(+ 1 2)");
  CHECK(dump_all("(1, # first\n 2)") == "(tuple 1 2)");
}

TEST_CASE("parser: newlines inside brackets are whitespace", "[parser][statement]") {
  CHECK(dump_all("(1,\n2)") == "(tuple 1 2)");
  CHECK(dump_all("[\n1\n,\n2\n]") == "(bracket 1 2)");
  CHECK(dump_all("f(\nx\n)") == "(call f x)");
  CHECK(dump_all("(1\n+ 2)\n3") == "(+ 1 2) 3");
}

TEST_CASE("parser: a line ending in an operator goes on to the next", "[parser][statement]") {
  CHECK(dump_all("1 +\n2") == "(+ 1 2)");
  CHECK(dump_all("1 *\n\n  2\n3") == "(* 1 2) 3");
  CHECK(dump_all("x =\n4") == "(= x 4)");
  CHECK(dump_all("p ==\nq") == "(== p q)");
  CHECK(dump_all("1\n+ 2") == "1 (plus 2)");  // an operator at the start of a line starts a statement
}

TEST_CASE("parser: assignment, function definition and expression", "[parser][statement]") {
  CHECK(dump_all("x = 1") == "(= x 1)");
  CHECK(dump_all("x = 2i + 1") == "(= x (+ (* 2 i) 1))");
  CHECK(dump_all("f = 2") == "(= f 2)");
  CHECK(dump_all("f(x) = x^2") == "(def f (x) (^ x 2))");
  CHECK(dump_all("f (x, y) = x*y") == "(def f (x y) (* x y))");
  CHECK(dump_all("g() = 1") == "(def g () 1)");
  CHECK(dump_all("f(x,\n y) = x") == "(def f (x y) x)");
  CHECK(dump_all("f(x)") == "(call f x)");
  CHECK(dump_all("f(x) + 1") == "(+ (call f x) 1)");
  CHECK(dump_all("x") == "x");
  CHECK(dump_all("f(x)\n= 1") == "(call f x) (error \"expected an expression, found '='\")");
}

TEST_CASE("parser: commands", "[parser][command]") {
  CHECK(dump_all(":help") == "(:help)");
  CHECK(dump_all(":help rot") == "(:help rot)");
  CHECK(dump_all(":digits 20") == "(:digits 20)");
  CHECK(dump_all(": format  json ascii") == "(:format json ascii)");
  CHECK(dump_all("x = 1; :vars # list\n:load a.qc;x") == "(= x 1) (:vars) (:load a.qc) x");
  CHECK(dump_all(":nosuchcommand") == "(:nosuchcommand)");
}

TEST_CASE("parser: expression spans cover their text, parentheses included", "[parser][span]") {
  const Source source("t", "(1 + 2) * x");
  const ParseResult result = parse(source);
  REQUIRE(result.statements.size() == 1);
  CHECK(result.statements[0].span == Span{0, 11});
  const lang::Expr& product = *std::get<lang::ExprStmt>(result.statements[0].node).expr;
  CHECK(product.span == Span{0, 11});
  const auto& binary = std::get<lang::Binary>(product.node);
  CHECK(binary.lhs->span == Span{0, 7});
  CHECK(binary.rhs->span == Span{10, 11});
  const auto& sum = std::get<lang::Binary>(binary.lhs->node);
  CHECK(sum.lhs->span == Span{1, 2});
}

TEST_CASE("parser: unary, call, tuple and bracket spans", "[parser][span]") {
  const Source source("t", "-√2°; f(x, 1); (a, b); [c]");
  const ParseResult result = parse(source);
  REQUIRE(result.statements.size() == 4);
  const auto expr = [&](std::size_t n) -> const lang::Expr& {
    return *std::get<lang::ExprStmt>(result.statements[n].node).expr;
  };
  CHECK(expr(0).span == Span{0, 7});
  const auto& neg = std::get<lang::Unary>(expr(0).node);
  CHECK(neg.op == lang::UnaryOp::neg);
  CHECK(neg.operand->span == Span{1, 7});
  CHECK(std::get<lang::Unary>(neg.operand->node).op == lang::UnaryOp::degree);
  const auto& call = std::get<lang::Call>(expr(1).node);
  CHECK(call.callee == "f");
  CHECK(call.callee_span == Span{9, 10});
  CHECK(expr(1).span == Span{9, 16});
  REQUIRE(call.args.size() == 2);
  CHECK(call.args[1]->span == Span{14, 15});
  CHECK(expr(2).span == Span{18, 24});
  CHECK(std::get<lang::Tuple>(expr(2).node).items.size() == 2);
  CHECK(expr(3).span == Span{26, 29});
  CHECK(std::get<lang::NumberLit>(std::get<lang::Call>(expr(1).node).args[1]->node).text == "1");
}

TEST_CASE("parser: statement fields and spans", "[parser][span]") {
  const Source source("t", "x = 1\nf(a, b) = a\n:digits 20 x");
  const ParseResult result = parse(source);
  REQUIRE(result.statements.size() == 3);
  CHECK_FALSE(result.incomplete);

  const auto& assign = std::get<lang::Assign>(result.statements[0].node);
  CHECK(assign.name == "x");
  CHECK(assign.name_span == Span{0, 1});
  CHECK(result.statements[0].span == Span{0, 5});

  const auto& def = std::get<lang::FunctionDef>(result.statements[1].node);
  CHECK(def.name == "f");
  CHECK(def.name_span == Span{6, 7});
  CHECK(def.params == std::vector<std::string>{"a", "b"});
  CHECK(def.param_spans == std::vector<Span>{{8, 9}, {11, 12}});
  CHECK(def.body->span == Span{16, 17});
  CHECK(result.statements[1].span == Span{6, 17});

  const auto& command = std::get<lang::Command>(result.statements[2].node);
  CHECK(command.name == "digits");
  CHECK(command.name_span == Span{19, 25});
  CHECK(command.args == std::vector<std::string>{"20", "x"});
  CHECK(command.arg_spans == std::vector<Span>{{26, 28}, {29, 30}});
  CHECK(result.statements[2].span == Span{18, 30});
}
