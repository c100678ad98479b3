// How many of one line's errors are shown: the rest still count, and the next line has its own.
#include <catch2/catch.hpp>

#include <string>

#include "capture.hpp"

using qc::test::Capture;

namespace {

std::string repeat(std::string_view part, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += part;
  return out;
}

}  // namespace

TEST_CASE("limits: a line shows at most 10 errors, and counts them all", "[eval][limits]") {
  qc::lang::Session s;
  Capture c(s);
  const auto run = [&](const std::string& text) {
    c.diagnostics.clear();
    return qc::lang::run(s, std::make_shared<const qc::diag::Source>("t", text), c).errors;
  };
  CHECK(run(repeat("1/0; ", 15).append("\n1/0\n")) == 16);
  REQUIRE(c.diagnostics.size() == 12);
  CHECK(c.diagnostics[0] == "1:3: error: division by zero");
  CHECK(c.diagnostics[9] == "1:48: error: division by zero");
  CHECK(c.diagnostics[10] == "1:53: note: more than 10 errors on this line; the rest are not shown");
  CHECK(c.diagnostics[11] == "2:3: error: division by zero");  // the next line has its own count
  // parse errors count the same; exactly 10 need no note
  CHECK(run(repeat(");", 10)) == 10);
  CHECK(c.diagnostics.size() == 10);
  CHECK(run(repeat(");", 50000)) == 50000);
  CHECK(c.diagnostics.size() == 11);
}
