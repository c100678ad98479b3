// The parser on bad input: each message and where it points, the rendered caret line (with tabs and
// multibyte characters), recovery at statement boundaries, the incomplete flag, and the limits on
// nesting and height that keep every tree walk off the end of the stack.
#include <catch2/catch.hpp>

#include "syntax_test.hpp"

using qc::diag::Source;
using qc::diag::Span;
using qc::lang::parse;
using qc::lang::ParseResult;
using qc::test::dump_all;
using qc::test::first_error;

namespace lang = qc::lang;

namespace {

// "LINE:COLUMN MESSAGE" of the first invalid statement of `text`, or "" if there is none.
std::string located(std::string text) {
  const Source source("t", std::move(text));
  for (const lang::Stmt& stmt : parse(source).statements) {
    if (const auto* invalid = std::get_if<lang::Invalid>(&stmt.node)) {
      const qc::diag::Location at = source.locate(invalid->diagnostic.span.begin);
      return std::to_string(at.line) + ':' + std::to_string(at.column) + ' ' + invalid->diagnostic.message;
    }
  }
  return "";
}

bool incomplete(std::string text) { return parse(Source("t", std::move(text))).incomplete; }

std::string repeat(std::string_view part, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += part;
  return out;
}

}  // namespace

TEST_CASE("errors: a missing operand names the operator before it", "[errors]") {
  CHECK(first_error("1 + )") ==
        "t:1:5: error: expected an expression after '+', found ')'\n"
        "1 + )\n"
        "    ^\n");
  CHECK(first_error("2 * ") ==
        "t:1:5: error: expected an expression after '*', found end of input\n"
        "2 * \n"
        "    ^\n");
  CHECK(first_error("2 *\n") ==
        "t:1:4: error: expected an expression after '*', found end of input\n"
        "2 *\n"
        "   ^\n");
  CHECK(first_error("2 *\n)") ==
        "t:2:1: error: expected an expression after '*', found ')'\n"
        ")\n"
        "^\n");
  CHECK(located("x = ") == "1:5 expected an expression after '=', found end of input");
  CHECK(located("2^") == "1:3 expected an expression after '^', found end of input");
  CHECK(located("-") == "1:2 expected an expression after '-', found end of input");
  CHECK(located("a × ;") == "1:5 expected an expression after '×', found ';'");
}

TEST_CASE("errors: a missing operand where no operator asks for one", "[errors]") {
  CHECK(located("()") == "1:2 expected an expression, found ')'");
  CHECK(located("[]") == "1:2 expected an expression, found ']'");
  CHECK(located("*2") == "1:1 expected an expression, found '*'");
  CHECK(located("= 2") == "1:1 expected an expression, found '='");
  CHECK(located("f(,)") == "1:3 expected an expression, found ','");
}

TEST_CASE("errors: a signed operand of '√' needs parentheses", "[errors]") {
  CHECK(located("√-2") ==
        "1:2 expected an expression after '√', found '-' (put a signed operand in parentheses: √(-x))");
  CHECK(dump_all("√(-2)") == "(sqrt (neg 2))");
}

TEST_CASE("errors: a trailing comma", "[errors]") {
  CHECK(located("(1, 2,)") == "1:7 expected an expression after ',', found ')'");
  CHECK(located("f(1,)") == "1:5 expected an expression after ',', found ')'");
  CHECK(located("[1,]") == "1:4 expected an expression after ',', found ']'");
}

TEST_CASE("errors: an unclosed bracket names where it opened", "[errors]") {
  CHECK(first_error("1 + (2") ==
        "t:1:7: error: expected ')' to close '(' at 1:5, found end of input\n"
        "1 + (2\n"
        "      ^\n");
  CHECK(located("[1, 2") == "1:6 expected ']' to close '[' at 1:1, found end of input");
  CHECK(located("(1]") == "1:3 expected ')' to close '(' at 1:1, found ']'");
  CHECK(located("[1)") == "1:3 expected ']' to close '[' at 1:1, found ')'");
  CHECK(located("f(x 2)") == "1:5 expected ')' to close '(' at 1:2, found number '2'");
  CHECK(located("x = [1,\n 2\n 3]") == "3:2 expected ']' to close '[' at 1:5, found number '3'");
}

TEST_CASE("errors: what cannot follow a complete expression", "[errors]") {
  CHECK(located("2 3") == "1:3 expected an operator or end of statement, found number '3'");
  CHECK(located("1 :x") == "1:3 expected an operator or end of statement, found ':'");
  CHECK(located("]") == "1:1 unexpected ']'");
  CHECK(located("1 ]") == "1:3 unexpected ']'");
  CHECK(located("(1))") == "1:4 unexpected ')'");
  CHECK(located("x = 1 = 2") == "1:7 unexpected '=': only a name or a function head f(x, ...) can be assigned");
  CHECK(located("2x = 4") == "1:4 unexpected '=': only a name or a function head f(x, ...) can be assigned");
}

TEST_CASE("errors: commands and definitions", "[errors]") {
  CHECK(located(":") == "1:2 expected a command name after ':', found end of input");
  CHECK(located(": ;") == "1:3 expected a command name after ':', found ';'");
  CHECK(located(":20") == "1:2 expected a command name after ':', found '20'");
  CHECK(located("f(x, x) = x") == "1:6 duplicate parameter 'x'");
  CHECK(located("f(x) = ") == "1:8 expected an expression after '=', found end of input");
}

TEST_CASE("errors: lexer errors become the statement's diagnostic", "[errors]") {
  CHECK(first_error("1 + 1.2.3") ==
        "t:1:5: error: malformed number '1.2.3'\n"
        "1 + 1.2.3\n"
        "    ^~~~~\n");
  CHECK(located("1 + $") == "1:5 unexpected character '$'");
  CHECK(located(std::string("x\0", 2)) == "1:2 NUL byte in input");
  CHECK(located("π\xC3(") == "1:2 invalid UTF-8 byte 0xC3");
  CHECK(located("1 # caf\xE9\n2") == "1:8 invalid UTF-8 byte 0xE9");
  CHECK(located(std::string(100001, '1') + "\n2") == "1:1 line too long (100001 bytes; the limit is 100000)");
  CHECK(dump_all(std::string(100001, '1') + "\n2") ==
        "(error \"line too long (100001 bytes; the limit is 100000)\") 2");
}

TEST_CASE("errors: the caret sits under multibyte characters and tabs", "[errors][render]") {
  CHECK(first_error("π × √") ==
        "t:1:6: error: expected an expression after '√', found end of input\n"
        "π × √\n"
        "     ^\n");
  CHECK(first_error("x = ×") ==
        "t:1:5: error: expected an expression after '=', found '×'\n"
        "x = ×\n"
        "    ^\n");
  CHECK(first_error("\tx\t×\t)") ==
        "t:1:6: error: expected an expression after '×', found ')'\n"
        "\tx\t×\t)\n"
        "\t \t \t^\n");
  CHECK(first_error("\tπ\t+") ==
        "t:1:5: error: expected an expression after '+', found end of input\n"
        "\tπ\t+\n"
        "\t \t ^\n");
}

TEST_CASE("errors: locations on later lines, after CRLF and after comments", "[errors][render]") {
  CHECK(first_error("x = 1\ny = )", "script.qc") ==
        "script.qc:2:5: error: expected an expression after '=', found ')'\n"
        "y = )\n"
        "    ^\n");
  CHECK(first_error("1 +\r\n") ==
        "t:1:4: error: expected an expression after '+', found end of input\n"
        "1 +\n"
        "   ^\n");
  CHECK(located("1 + # note\n") == "1:11 expected an expression after '+', found end of input");
  CHECK(located("\xEF\xBB\xBF)") == "1:1 unexpected ')'");
}

TEST_CASE("errors: an error ends its own statement only", "[errors][recovery]") {
  CHECK(dump_all("1 + 2; 3 +* 4; 5") == "(+ 1 2) (error \"expected an expression after '+', found '*'\") 5");
  CHECK(dump_all("a = 1\nb = (2 3)\nc = 3") ==
        "(= a 1) (error \"expected ')' to close '(' at 2:5, found number '3'\") (= c 3)");
  CHECK(dump_all("1\n2 $ 3\n4") == "1 (error \"unexpected character '$'\") 4");
  CHECK(dump_all("(1 2\n3)\n4") == "(error \"expected ')' to close '(' at 1:1, found number '2'\") 4");
  CHECK(dump_all("1 ) 3\n2") == "(error \"unexpected ')'\") 2");
  // Skipping follows brackets too: the '(' left open makes the newline whitespace.
  CHECK(dump_all("1 ) (\n2") == "(error \"unexpected ')'\")");
}

TEST_CASE("errors: an unterminated string ends its statement at its line, even inside brackets", "[errors][recovery]") {
  // The closing quote and bracket are lost inside the string; the next lines are statements.
  CHECK(dump_all("euler(k, \"ZYX)\n1+1\n2+2") ==
        "(error \"unterminated string: a '\\\"' is missing before the end of the line\") (+ 1 1) (+ 2 2)");
  CHECK(located("[1, \"a\n]") == "1:5 unterminated string: a '\"' is missing before the end of the line");
  const ParseResult result = parse(Source("t", "f(\"ab\n:digits 20"));
  REQUIRE(result.statements.size() == 2);
  CHECK(std::holds_alternative<lang::Command>(result.statements[1].node));
  CHECK(!result.incomplete);
}

TEST_CASE("errors: inside a bracket that never closes, the statement runs to the end", "[errors][recovery]") {
  CHECK(dump_all("x = 1\ny = (2 3\nz = 4") == "(= x 1) (error \"expected ')' to close '(' at 2:5, found number '3'\")");
  // ';' still ends it.
  CHECK(dump_all("y = (2 3; z = 4") == "(error \"expected ')' to close '(' at 1:5, found number '3'\") (= z 4)");
}

TEST_CASE("errors: an invalid statement keeps its place and its span", "[errors][recovery]") {
  const Source source("t", "1; 2 +* 3; 4");
  const ParseResult result = parse(source);
  REQUIRE(result.statements.size() == 3);
  CHECK(std::holds_alternative<lang::ExprStmt>(result.statements[0].node));
  const auto& invalid = std::get<lang::Invalid>(result.statements[1].node);
  CHECK(invalid.diagnostic.severity == qc::diag::Severity::error);
  CHECK(invalid.diagnostic.span == Span{6, 7});
  CHECK(result.statements[1].span == Span{3, 9});
  CHECK(std::holds_alternative<lang::ExprStmt>(result.statements[2].node));
  CHECK(result.statements[2].span == Span{11, 12});
}

TEST_CASE("errors: the end of input inside a bracket makes the parse incomplete", "[errors][incomplete]") {
  CHECK(incomplete("(1,"));
  CHECK(incomplete("(1"));
  CHECK(incomplete("(1 +"));
  CHECK(incomplete("[1, [2"));
  CHECK(incomplete("f(x"));
  CHECK(incomplete("f(x,\n"));
  CHECK(incomplete("f(x) = (x +"));
  CHECK(incomplete("x = 1; (2,"));
  CHECK(incomplete("(\n"));
}

TEST_CASE("errors: the end of input right after an operator makes the parse incomplete", "[errors][incomplete]") {
  CHECK(incomplete("1 +"));
  CHECK(incomplete("1 +\n"));
  CHECK(incomplete("1 *\n\n"));
  CHECK(incomplete("f(x) ="));
  CHECK(incomplete("x =\n"));
  CHECK(incomplete("p ==\n"));
  CHECK(incomplete("2^"));
  CHECK(incomplete("√"));
}

TEST_CASE("errors: other errors, and the end of input after a complete operand, are not incomplete",
          "[errors][incomplete]") {
  CHECK_FALSE(incomplete("1 +\n)"));
  CHECK_FALSE(incomplete("v."));
  CHECK_FALSE(incomplete("(1 2"));
  CHECK_FALSE(incomplete("(1]"));
  CHECK_FALSE(incomplete("(1;"));
  CHECK_FALSE(incomplete(")"));
  CHECK_FALSE(incomplete("(1, $"));
  CHECK_FALSE(incomplete(""));
  CHECK_FALSE(incomplete("(1, 2)"));
  CHECK_FALSE(incomplete(std::string(100000, '(')));
}

TEST_CASE("errors: nesting is limited to 200 levels", "[errors][limits]") {
  CHECK(dump_all(std::string(200, '(') + "1" + std::string(200, ')')) == "1");
  CHECK(located(std::string(201, '(') + "1" + std::string(201, ')')) ==
        "1:201 expression nested too deeply (limit 200)");
  CHECK(dump_all(std::string(200, '[') + "1" + std::string(200, ']')) ==
        repeat("(bracket ", 200) + "1" + std::string(200, ')'));
  CHECK(dump_all(repeat("-", 200) + "x") == repeat("(neg ", 200) + "x" + std::string(200, ')'));
  CHECK(located(repeat("√", 201) + "2") == "1:201 expression nested too deeply (limit 200)");
  CHECK(located(repeat("2^", 201) + "2") == "1:402 expression nested too deeply (limit 200)");
  CHECK(located(repeat("f(", 201) + "x") == "1:402 expression nested too deeply (limit 200)");
  CHECK(located(std::string(100, '(') + std::string(101, '-') + "1") ==
        "1:201 expression nested too deeply (limit 200)");
}

TEST_CASE("errors: very deep input is an error, not a stack overflow", "[errors][limits]") {
  const ParseResult parens = parse(Source("t", std::string(100000, '(')));
  REQUIRE(parens.statements.size() == 1);
  CHECK(qc::lang::dump(parens.statements[0]) == "(error \"expression nested too deeply (limit 200)\")");
  CHECK(located(std::string(100000, '-')) == "1:201 expression nested too deeply (limit 200)");
  CHECK(located(std::string(99999, '-') + "1") == "1:201 expression nested too deeply (limit 200)");
  CHECK(dump_all(std::string(201, '(') + "1; 2") == "(error \"expression nested too deeply (limit 200)\") 2");
}

TEST_CASE("errors: trees are limited to 1000 levels of operations", "[errors][limits]") {
  // (strings built with append: g++ 12 -O2 warns falsely, -Wrestrict, on "literal" + std::string)
  const ParseResult sum = parse(Source("t", std::string("1").append(repeat("+1", 999))));
  REQUIRE(sum.statements.size() == 1);
  CHECK(std::holds_alternative<lang::ExprStmt>(sum.statements[0].node));
  CHECK(located(std::string("1").append(repeat("+1", 1000))) ==
        "1:2000 expression too complex (more than 1000 nested operations)");
  CHECK(dump_all(std::string("x").append(repeat("°", 999))).starts_with("(deg (deg "));
  CHECK(located(std::string("x").append(repeat("°", 1000))) ==
        "1:1001 expression too complex (more than 1000 nested operations)");
  // A chain over many lines inside brackets: no line is long, the tree would be.
  CHECK(located(std::string("(1").append(repeat("\n+1", 5000)).append(")")) ==
        "1001:1 expression too complex (more than 1000 nested operations)");
}

TEST_CASE("errors: a :command typed without its ':' gets a hint", "[errors]") {
  // help rot is the product help·rot, which the evaluator answers with the same hint
  CHECK(located("help 2") ==
        "1:6 expected an operator or end of statement, found number '2'; commands start with ':' (:help, :quit)");
  CHECK(located("x = 1; exit 0") ==
        "1:13 expected an operator or end of statement, found number '0'; commands start with ':' (:help, :quit)");
  CHECK(located("helpme 3") == "1:8 expected an operator or end of statement, found number '3'");
}
