// The lexer: every token kind, number forms and where a number stops, names, whitespace, CRLF,
// comments, the byte order mark, command lines, and each input it rejects.
#include <catch2/catch.hpp>

#include <string>

#include "diag/source.hpp"
#include "lang/lexer.hpp"

using qc::diag::Source;
using qc::diag::Span;
using qc::lang::lex;
using qc::lang::Token;
using qc::lang::TokenKind;

namespace {

std::string kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::number: return "number";
    case TokenKind::string: return "string";
    case TokenKind::identifier: return "identifier";
    case TokenKind::word: return "word";
    case TokenKind::plus: return "plus";
    case TokenKind::minus: return "minus";
    case TokenKind::star: return "star";
    case TokenKind::middle_dot: return "middle_dot";
    case TokenKind::slash: return "slash";
    case TokenKind::cross: return "cross";
    case TokenKind::caret: return "caret";
    case TokenKind::degree: return "degree";
    case TokenKind::sqrt: return "sqrt";
    case TokenKind::cube_root: return "cube_root";
    case TokenKind::fourth_root: return "fourth_root";
    case TokenKind::equals: return "equals";
    case TokenKind::equal_equal: return "equal_equal";
    case TokenKind::not_equal: return "not_equal";
    case TokenKind::tilde_equal: return "tilde_equal";
    case TokenKind::period: return "period";
    case TokenKind::comma: return "comma";
    case TokenKind::semicolon: return "semicolon";
    case TokenKind::colon: return "colon";
    case TokenKind::left_paren: return "left_paren";
    case TokenKind::right_paren: return "right_paren";
    case TokenKind::left_bracket: return "left_bracket";
    case TokenKind::right_bracket: return "right_bracket";
    case TokenKind::left_angle: return "left_angle";
    case TokenKind::right_angle: return "right_angle";
    case TokenKind::double_bar: return "double_bar";
    case TokenKind::bar: return "bar";
    case TokenKind::superscript: return "superscript";
    case TokenKind::newline: return "newline";
    case TokenKind::end_of_input: return "end_of_input";
    case TokenKind::error: return "error";
  }
  return "?";
}

// The tokens of `text` as "kind:text" (errors as "error:message"), space-separated, without the
// final end_of_input.
std::string tokens(std::string text) {
  const Source source("t", std::move(text));
  std::string out;
  for (const Token& token : lex(source)) {
    if (token.kind == TokenKind::end_of_input) break;
    if (!out.empty()) out += ' ';
    out += kind_name(token.kind) + ':' + (token.kind == TokenKind::error ? token.message : std::string(token.text));
  }
  return out;
}

std::vector<Span> spans(const Source& source) {
  std::vector<Span> out;
  for (const Token& token : lex(source)) out.push_back(token.span);
  return out;
}

}  // namespace

TEST_CASE("lexer: every operator", "[lexer]") {
  CHECK(tokens("+ - * · / × ^ ° √ = , ; ( ) [ ] == != ~= .") ==
        "plus:+ minus:- star:* middle_dot:· slash:/ cross:× caret:^ degree:° sqrt:√ equals:= comma:, "
        "semicolon:; left_paren:( right_paren:) left_bracket:[ right_bracket:] equal_equal:== not_equal:!= "
        "tilde_equal:~= period:.");
  CHECK(tokens("x:") == "identifier:x colon::");
}

TEST_CASE("lexer: operators need no spaces", "[lexer]") {
  CHECK(tokens("2·π×(x)") == "number:2 middle_dot:· identifier:π cross:× left_paren:( identifier:x right_paren:)");
}

TEST_CASE("lexer: number forms are kept as written", "[lexer]") {
  CHECK(tokens("12 3.25 .5 1. 1e-3 2E+5 7e2 0.5e10") ==
        "number:12 number:3.25 number:.5 number:1. number:1e-3 number:2E+5 number:7e2 number:0.5e10");
}

TEST_CASE("lexer: an exponent is taken only when complete", "[lexer]") {
  CHECK(tokens("2eps") == "number:2 identifier:eps");
  CHECK(tokens("2e") == "number:2 identifier:e");
  CHECK(tokens("2e+") == "number:2 identifier:e plus:+");
  CHECK(tokens("2E-x") == "number:2 identifier:E minus:- identifier:x");
  CHECK(tokens("1e-3") == "number:1e-3");
}

TEST_CASE("lexer: a letter after a number starts a new token", "[lexer]") {
  CHECK(tokens("4k") == "number:4 identifier:k");
  CHECK(tokens("2.i") == "number:2. identifier:i");
  CHECK(tokens("3√2") == "number:3 sqrt:√ number:2");
  CHECK(tokens("2π") == "number:2 identifier:π");
}

TEST_CASE("lexer: a second decimal point makes a malformed number", "[lexer]") {
  CHECK(tokens("1.2.3") == "error:malformed number '1.2.3'");
  CHECK(tokens("1..2") == "error:malformed number '1..2'");
  CHECK(tokens(".5.5 + 1") == "error:malformed number '.5.5' plus:+ number:1");
  CHECK(tokens("1e5.2k") == "error:malformed number '1e5.2k'");
  const Source source("t", "x+1.2.3");
  CHECK(spans(source)[2] == Span{2, 7});
}

TEST_CASE("lexer: a point that starts no number is the period of a component", "[lexer]") {
  CHECK(tokens(". 5") == "period:. number:5");
  CHECK(tokens("v.x") == "identifier:v period:. identifier:x");
  CHECK(tokens("q.w+.5") == "identifier:q period:. identifier:w plus:+ number:.5");
}

TEST_CASE("lexer: '==' is one token, '= =' two, and '!' or '~' alone are unexpected", "[lexer]") {
  CHECK(tokens("a==b!=c~=d") ==
        "identifier:a equal_equal:== identifier:b not_equal:!= identifier:c tilde_equal:~= identifier:d");
  CHECK(tokens("a = = b") == "identifier:a equals:= equals:= identifier:b");
  CHECK(tokens("===") == "equal_equal:== equals:=");
  CHECK(tokens("!x") == "error:unexpected character '!' identifier:x");
  CHECK(tokens("~x") == "error:unexpected character '~' identifier:x");
}

TEST_CASE("lexer: names, including π and ε", "[lexer]") {
  CHECK(tokens("x_1 _a B2 ans") == "identifier:x_1 identifier:_a identifier:B2 identifier:ans");
  CHECK(tokens("π ε πr") == "identifier:π identifier:ε identifier:πr");
  // as the lecture writes them: Greek letters, combining marks, subscripts, ε in a longer name
  CHECK(tokens("θ α₁ v̂ q̌ qε x₂₃ Ω") == "identifier:θ identifier:α₁ identifier:v̂ identifier:q̌ identifier:qε "
                                        "identifier:x₂₃ identifier:Ω");
  CHECK(tokens("2ε 1θ") == "number:2 identifier:ε number:1 identifier:θ");
  // a combining mark or a subscript does not start a name
  CHECK(tokens("\xCC\x82x") == "error:unexpected character U+0302 identifier:x");
  CHECK(tokens("₁") == "error:unexpected character '₁' (U+2081)");
}

TEST_CASE("lexer: superscript powers, the minus sign, norms and inner products", "[lexer]") {
  CHECK(tokens("q⁻¹ i² x¹⁰ y⁺³") == "identifier:q superscript:⁻¹ identifier:i superscript:² identifier:x "
                                      "superscript:¹⁰ identifier:y superscript:⁺³");
  CHECK(tokens("x⁻ 1") == "identifier:x error:a superscript sign needs superscript digits after it (q⁻¹) number:1");
  CHECK(tokens("1 − 2 ⋅ 3") == "number:1 minus:− number:2 middle_dot:⋅ number:3");
  CHECK(tokens("‖q‖ ⟨v, u⟩") == "double_bar:‖ identifier:q double_bar:‖ left_angle:⟨ identifier:v comma:, "
                                  "identifier:u right_angle:⟩");
}

TEST_CASE("lexer: spaces, tabs and comments separate tokens", "[lexer]") {
  CHECK(tokens(" \t1\t \t2  ") == "number:1 number:2");
  CHECK(tokens("1 # one √ π\n2 #") == "number:1 newline:\n number:2");
  CHECK(tokens("#only") == "");
}

TEST_CASE("lexer: a newline is a token, CRLF included", "[lexer]") {
  CHECK(tokens("1\n2\r\n3") == "number:1 newline:\n number:2 newline:\r\n number:3");
  CHECK(tokens("1 # c\r\n2") == "number:1 newline:\r\n number:2");
  const Source source("t", "1\r\n2");
  CHECK(spans(source) == std::vector<Span>{{0, 1}, {1, 3}, {3, 4}, {4, 4}});
}

TEST_CASE("lexer: a carriage return alone is rejected", "[lexer]") {
  CHECK(tokens("1\r2") == "number:1 error:unexpected character U+000D number:2");
}

TEST_CASE("lexer: a leading byte order mark is skipped", "[lexer]") {
  const Source source("t", "\xEF\xBB\xBFx");
  CHECK(tokens(source.text()) == "identifier:x");
  CHECK(spans(source) == std::vector<Span>{{3, 4}, {4, 4}});
  CHECK(tokens("x\xEF\xBB\xBF") == "identifier:x error:unexpected character U+FEFF");
}

TEST_CASE("lexer: spans are byte ranges, columns count code points", "[lexer]") {
  const Source source("t", "\t√x × 2");  // √: bytes 1-3, x: 4, ×: 6-7, 2: 9
  CHECK(spans(source) == std::vector<Span>{{1, 4}, {4, 5}, {6, 8}, {9, 10}, {10, 10}});
  CHECK(source.locate(4) == qc::diag::Location{1, 3});
  CHECK(source.locate(9) == qc::diag::Location{1, 7});
}

TEST_CASE("lexer: the input ends with an empty end_of_input token", "[lexer]") {
  const Source source("t", "1 ");
  const std::vector<Token> result = lex(source);
  REQUIRE(result.size() == 2);
  CHECK(result[1].kind == TokenKind::end_of_input);
  CHECK(result[1].span == Span{2, 2});
  CHECK(lex(Source("t", "")).size() == 1);
}

TEST_CASE("lexer: NUL bytes are rejected", "[lexer]") {
  CHECK(tokens(std::string("1\0 2", 4)) == "number:1 error:NUL byte in input number:2");
  CHECK(tokens(std::string("1 # \0", 5)) == "number:1 error:NUL byte in input");
  const Source source("t", std::string("x\0", 2));
  CHECK(spans(source)[1] == Span{1, 2});
}

TEST_CASE("lexer: invalid UTF-8 is rejected at its first bad byte", "[lexer]") {
  CHECK(tokens("\xC3(") == "error:invalid UTF-8 byte 0xC3 left_paren:(");
  CHECK(tokens("caf\xE9") == "identifier:caf error:invalid UTF-8 byte 0xE9");
  CHECK(tokens("\x80") == "error:invalid UTF-8 byte 0x80");
  CHECK(tokens("\xC0\xAF") == "error:invalid UTF-8 byte 0xC0 error:invalid UTF-8 byte 0xAF");      // overlong '/'
  CHECK(tokens("\xED\xA0\x80").starts_with("error:invalid UTF-8 byte 0xED "));                    // a surrogate
  CHECK(tokens("\xF4\x90\x80\x80").starts_with("error:invalid UTF-8 byte 0xF4 "));                // past U+10FFFF
  CHECK(tokens("\xE2\x88") == "error:invalid UTF-8 byte 0xE2 error:invalid UTF-8 byte 0x88");     // cut-off '√'
  CHECK(tokens("1 # \xFF") == "number:1 error:invalid UTF-8 byte 0xFF");
}

TEST_CASE("lexer: other characters are unexpected, invisible ones shown by code point", "[lexer]") {
  CHECK(tokens("1 $") == "number:1 error:unexpected character '$'");
  CHECK(tokens("`") == "error:unexpected character '`'");
  CHECK(tokens("q' q̄ |v| <v, u>") == "identifier:q bar:' identifier:q bar:̄ double_bar:| identifier:v double_bar:| "
                                      "left_angle:< identifier:v comma:, identifier:u right_angle:>");
  CHECK(tokens("1\x01") == "number:1 error:unexpected character U+0001");
  CHECK(tokens("1\xC2\xA0+") == "number:1 error:unexpected character U+00A0 plus:+");       // no-break space
  CHECK(tokens("\xE2\x80\x8B") == "error:unexpected character U+200B");                     // zero-width space
  CHECK(tokens("1 ‐ 2") == "number:1 error:unexpected character '‐' (U+2010) number:2");  // hyphen
  CHECK(tokens("ℵ") == "error:unexpected character 'ℵ' (U+2135)");
}

TEST_CASE("lexer: a line longer than the limit is rejected whole", "[lexer]") {
  const std::string long_line(qc::lang::max_line_bytes + 1, 'x');
  CHECK(tokens(long_line + "\n1") == "error:line too long (100001 bytes; the limit is 100000) newline:\n number:1");
  const Source source("t", "1\n" + long_line);
  CHECK(spans(source)[2] == Span{2, 2});
  // The limit itself is allowed, and a line end does not count.
  CHECK(tokens("#" + std::string(qc::lang::max_line_bytes - 1, 'a') + "\r\n2") == "newline:\r\n number:2");
}

TEST_CASE("lexer: a ':' that starts a statement begins a command line of words", "[lexer]") {
  CHECK(tokens(":help rot") == "colon:: identifier:help word:rot");
  CHECK(tokens(": load my-file.qc  ../b # note\n1") ==
        "colon:: identifier:load word:my-file.qc word:../b newline:\n number:1");
  CHECK(tokens("x; :digits 20;y") ==
        "identifier:x semicolon:; colon:: identifier:digits word:20 semicolon:; identifier:y");
  CHECK(tokens(":20 π") == "colon:: word:20 word:π");
  CHECK(tokens(":a b\r\n") == "colon:: identifier:a word:b newline:\r\n");
}

TEST_CASE("lexer: a ':' anywhere else is an operator", "[lexer]") {
  CHECK(tokens("1 :a b") == "number:1 colon:: identifier:a identifier:b");
  CHECK(tokens("(\n:a)") == "left_paren:( newline:\n colon:: identifier:a right_paren:)");
  // ';' ends a statement even inside a bracket, and so does a newline once the bracket is closed.
  CHECK(tokens("(;:a b)") == "left_paren:( semicolon:; colon:: identifier:a word:b)");
  CHECK(tokens("[1]\n:a") == "left_bracket:[ number:1 right_bracket:] newline:\n colon:: identifier:a");
}

TEST_CASE("lexer: command words reject what the rest of the input rejects", "[lexer]") {
  CHECK(tokens(std::string(":a b\0c", 6)) == "colon:: identifier:a word:b error:NUL byte in input word:c");
  CHECK(tokens(":a \xFF") == "colon:: identifier:a error:invalid UTF-8 byte 0xFF");
  CHECK(tokens(":a b\rc") == "colon:: identifier:a word:b error:unexpected character U+000D word:c");
}

TEST_CASE("lexer: a string is checked like the rest of the input", "[lexer]") {
  // The first bad byte is the error, with the span on that byte; the rest of the string is skipped.
  CHECK(tokens(std::string("\"a\0b\" 1", 7)) == "error:NUL byte in input number:1");
  CHECK(tokens("\"\xFF\"") == "error:invalid UTF-8 byte 0xFF");
  CHECK(tokens("\"Z\xC3(\xFF\" 2") == "error:invalid UTF-8 byte 0xC3 number:2");
  CHECK(spans(Source("t", std::string("(\"ab\0\")", 7)))[1] == Span{4, 5});
  CHECK(tokens("\"ZYX π\"") == "string:\"ZYX π\"");
}

TEST_CASE("lexer: an unterminated string ends its statement at the line end", "[lexer]") {
  // Inside a bracket too: a ':' on the next line starts a command line again.
  CHECK(tokens("f(\"ab\n:help") ==
        "identifier:f left_paren:( error:unterminated string: a '\"' is missing before the end of the line "
        "newline:\n colon:: identifier:help");
  const std::vector<Token> result = lex(Source("t", "(\"a\n1"));
  REQUIRE(result.size() == 5);
  CHECK(result[1].ends_statement);
  CHECK(!result[0].ends_statement);
}

TEST_CASE("lexer: the cube and fourth root signs", "[lexer]") {
  CHECK(tokens("∛2 ∜x 3∛2") == "cube_root:∛ number:2 fourth_root:∜ identifier:x number:3 cube_root:∛ number:2");
}
