// Source positions and the diagnostic renderer: lines, code-point columns, CRLF, a byte order mark,
// the end of the input, and caret lines with tabs and multibyte characters.
#include <catch2/catch.hpp>

#include "diag/diagnostic.hpp"
#include "diag/source.hpp"

using qc::diag::Diagnostic;
using qc::diag::Location;
using qc::diag::render;
using qc::diag::Severity;
using qc::diag::Source;

namespace {

bool at(const Source& source, std::uint32_t byte, int line, int column) {
  return source.locate(byte) == Location{line, column};
}

}  // namespace

TEST_CASE("a final newline does not start another line", "[source]") {
  CHECK(Source("t", "").line_count() == 1);
  CHECK(Source("t", "a").line_count() == 1);
  CHECK(Source("t", "a\n").line_count() == 1);
  CHECK(Source("t", "\n").line_count() == 1);
  CHECK(Source("t", "a\nb").line_count() == 2);
  CHECK(Source("t", "a\n\n").line_count() == 2);
}

TEST_CASE("line text has no line end and no trailing carriage return", "[source]") {
  const Source source("t", "ab\r\ncd\n\nx\r");
  CHECK(source.line_count() == 4);
  CHECK(source.line_text(1) == "ab");
  CHECK(source.line_text(2) == "cd");
  CHECK(source.line_text(3) == "");
  CHECK(source.line_text(4) == "x");
  CHECK(source.line_text(0) == "");
  CHECK(source.line_text(5) == "");
}

TEST_CASE("locate gives 1-based lines and columns", "[source]") {
  const Source source("t", "ab\ncd");
  CHECK(at(source, 0, 1, 1));
  CHECK(at(source, 1, 1, 2));
  CHECK(at(source, 2, 1, 3));  // the newline: one past the line's last character
  CHECK(at(source, 3, 2, 1));
  CHECK(at(source, 5, 2, 3));  // the end of the input
  CHECK(at(source, 99, 2, 3));
}

TEST_CASE("the end of a text ending in a newline is on the last line", "[source]") {
  CHECK(at(Source("t", "1 +\n"), 4, 1, 4));
  CHECK(at(Source("t", "1 +\r\n"), 5, 1, 4));
  CHECK(at(Source("t", ""), 0, 1, 1));
}

TEST_CASE("a carriage return before a newline is not a column", "[source]") {
  const Source source("t", "ab\r\ncd");
  CHECK(at(source, 2, 1, 3));
  CHECK(at(source, 3, 1, 3));
  CHECK(at(source, 4, 2, 1));
}

TEST_CASE("columns count code points and a tab as one", "[source]") {
  const Source source("t", "π × x");  // π: bytes 0-1, ×: bytes 3-4, x: byte 6
  CHECK(at(source, 3, 1, 3));
  CHECK(at(source, 5, 1, 4));
  CHECK(at(source, 6, 1, 5));
  const Source tabbed("t", "\tπ\t+");  // π: bytes 1-2, '+': byte 4
  CHECK(at(tabbed, 1, 1, 2));
  CHECK(at(tabbed, 4, 1, 4));
  CHECK(at(tabbed, 5, 1, 5));
}

TEST_CASE("a byte order mark is not part of line 1", "[source]") {
  const Source source("t", "\xEF\xBB\xBF" "ab\ncd");
  CHECK(source.line_text(1) == "ab");
  CHECK(at(source, 0, 1, 1));
  CHECK(at(source, 3, 1, 1));
  CHECK(at(source, 4, 1, 2));
  CHECK(at(source, 6, 2, 1));
}

TEST_CASE("render writes the header, the line and a caret", "[render]") {
  const Source source("input.qc", "1 + )");
  CHECK(render(source, {Severity::error, {4, 5}, "expected an expression after '+', found ')'"}, false) ==
        "input.qc:1:5: error: expected an expression after '+', found ')'\n"
        "1 + )\n"
        "    ^\n");
}

TEST_CASE("render marks the rest of the span with tildes, on its first line only", "[render]") {
  CHECK(render(Source("t", "1.2.3"), {Severity::error, {0, 5}, "m"}, false) == "t:1:1: error: m\n1.2.3\n^~~~~\n");
  CHECK(render(Source("t", "ab\ncd"), {Severity::error, {0, 4}, "m"}, false) == "t:1:1: error: m\nab\n^~\n");
  CHECK(render(Source("t", "ab"), {Severity::error, {1, 1}, "m"}, false) == "t:1:2: error: m\nab\n ^\n");
}

TEST_CASE("render counts multibyte characters as one column", "[render]") {
  // '€' is three bytes and one character: just a caret, under it.
  CHECK(render(Source("t", "π × €"), {Severity::error, {6, 9}, "m"}, false) == "t:1:5: error: m\nπ × €\n    ^\n");
  CHECK(render(Source("t", "π×x"), {Severity::error, {0, 4}, "m"}, false) == "t:1:1: error: m\nπ×x\n^~\n");
}

TEST_CASE("render copies tabs into the caret line", "[render]") {
  CHECK(render(Source("t", "\tπ\t+"), {Severity::error, {5, 5}, "m"}, false) == "t:1:5: error: m\n\tπ\t+\n\t \t ^\n");
}

TEST_CASE("render shows the right line of a CRLF text without its carriage return", "[render]") {
  CHECK(render(Source("t", "a\r\nb c\r\n"), {Severity::error, {5, 6}, "m"}, false) == "t:2:3: error: m\nb c\n  ^\n");
}

TEST_CASE("render places the end of input after the last line", "[render]") {
  CHECK(render(Source("t", "1 +\n"), {Severity::error, {4, 4}, "m"}, false) == "t:1:4: error: m\n1 +\n   ^\n");
  CHECK(render(Source("t", ""), {Severity::error, {0, 0}, "m"}, false) == "t:1:1: error: m\n\n^\n");
  CHECK(render(Source("t", "\xEF\xBB\xBF)"), {Severity::error, {3, 4}, "m"}, false) == "t:1:1: error: m\n)\n^\n");
}

TEST_CASE("render labels each severity, in color only when asked", "[render]") {
  const Source source("t", "x");
  CHECK(render(source, {Severity::warning, {0, 1}, "m"}, false) == "t:1:1: warning: m\nx\n^\n");
  CHECK(render(source, {Severity::note, {0, 1}, "m"}, false) == "t:1:1: note: m\nx\n^\n");
  CHECK(render(source, {Severity::error, {0, 1}, "m"}, true) == "t:1:1: \033[1;31merror:\033[0m m\nx\n^\n");
  CHECK(render(source, {Severity::warning, {0, 1}, "m"}, true) == "t:1:1: \033[1;35mwarning:\033[0m m\nx\n^\n");
  CHECK(render(source, {Severity::note, {0, 1}, "m"}, true) == "t:1:1: \033[1;36mnote:\033[0m m\nx\n^\n");
}

TEST_CASE("render echoes an excerpt of 80 characters either side of the caret of a long line", "[render]") {
  // Line: 100 'a', then "+ )", then 100 'b'; the caret on ')' at column 103.
  const std::string line = std::string(100, 'a') + "+ )" + std::string(100, 'b');
  const std::string out = render(Source("t", line), {Severity::error, {102, 103}, "m"}, false);
  const std::string excerpt = "…" + std::string(78, 'a') + "+ )" + std::string(79, 'b') + "…";
  CHECK(out == "t:1:103: error: m\n" + excerpt + "\n" + std::string(81, ' ') + "^\n");
  // A short side is not cut; the tildes stop where the excerpt does.
  const std::string tail(300, 'x');
  CHECK(render(Source("t", "π" + tail), {Severity::error, {0, 302}, "m"}, false) ==
        "t:1:1: error: m\nπ" + std::string(79, 'x') + "…\n^" + std::string(79, '~') + "\n");
  // Cut inside multibyte characters only at their first byte.
  std::string pis;
  for (int i = 0; i < 200; ++i) pis += "π";
  const std::string rendered = render(Source("t", pis), {Severity::error, {200, 202}, "m"}, false);
  std::string shown;
  for (int i = 0; i < 160; ++i) shown += "π";
  CHECK(rendered == "t:1:101: error: m\n…" + shown + "…\n" + std::string(81, ' ') + "^\n");
}

TEST_CASE("locate is the same forwards, backwards and across lines", "[source]") {
  const Source source("t", "π×x\nab√c d");
  // bytes: π 0-1, × 2-3, x 4, newline 5, a 6, b 7, √ 8-10, c 11, space 12, d 13
  CHECK(source.locate(5) == Location{1, 4});
  CHECK(source.locate(2) == Location{1, 2});
  CHECK(source.locate(0) == Location{1, 1});
  CHECK(source.locate(4) == Location{1, 3});
  CHECK(source.locate(11) == Location{2, 4});
  CHECK(source.locate(6) == Location{2, 1});
  CHECK(source.locate(13) == Location{2, 6});
  CHECK(source.locate(8) == Location{2, 3});
}
