// What one statement may spend (evaluation depth through user functions, evaluation steps) and how
// many of one line's errors are shown: every limit ends its statement with an error that names it,
// the next statement runs, and the session keeps its state.
#include <catch2/catch.hpp>

#include <string>

#include "capture.hpp"
#include "lang/eval/evaluator.hpp"

using qc::test::Capture;
using qc::test::eval_in;

namespace {

std::string repeat(std::string_view part, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += part;
  return out;
}

}  // namespace

TEST_CASE("limits: depth is bounded through the calls of user functions", "[eval][limits]") {
  // 100 calls (the call limit) of a body 36 levels tall (the height limit is 1000): 3600 levels,
  // which used to exhaust the stack (SIGSEGV) before either limit was reached.
  qc::lang::Session s;
  std::vector<std::string> errors;
  auto values = eval_in(s, std::string("f(x) = f(x)").append(repeat("+1", 35)).append("\nf(1)\n7\n"), &errors);
  CHECK(values == std::vector<std::string>{"7"});
  REQUIRE(errors.size() == 1);
  // reported where the statement calls f, not somewhere inside the body
  CHECK(errors[0] ==
        "2:1: error: evaluation nested too deeply (at most 2000 levels, counted through the calls of user functions, "
        "and what the stack holds)");
  // a tall tree alone, and recursion that ends in time, still work
  values = eval_in(s, std::string("1").append(repeat("+1", 999)), &errors);
  CHECK(errors.empty());
  CHECK(values == std::vector<std::string>{"1000"});
}

TEST_CASE("limits: the steps of one statement are bounded", "[eval][limits]") {
  // f_n doubles the work of f_(n-1): f30(1) is 2^31 calls, which ran for minutes.
  std::string program = "f0(x) = x\n";
  // (appended piece by piece: g++ 12 warns falsely on "literal" + std::string temporaries)
  for (int n = 1; n <= 30; ++n) {
    std::string prev = "f";
    prev.append(std::to_string(n - 1)).append("(x)");
    program.append("f").append(std::to_string(n)).append("(x) = ").append(prev).append(" + ").append(prev).append("\n");
  }
  qc::lang::Session s;
  CHECK(s.limits.max_steps == 10'000'000);  // the limit a session starts with (README, man page)
  // The test lowers it, so that it walks a few thousand steps, not 10^7, and holds in any build on
  // a busy machine. f_n(1) takes 6·2^n - 3 steps (f0(1): 3, f_n: its call, the sum and twice
  // f_(n-1)'s), f8(1) 1533 and f9(1) 3069, so f8 fits under 2000 and f9 does not.
  s.limits.max_steps = 2000;
  std::vector<std::string> errors;
  auto values = eval_in(s, program + "f5(1)\nf8(1)\nf9(1)\nf30(1)\nf3(1)\n", &errors);
  CHECK(values == std::vector<std::string>{"32", "256", "8"});
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "34:1: error: evaluation takes more than 2000 steps (the limit for one statement)");
  CHECK(errors[1] == "35:1: error: evaluation takes more than 2000 steps (the limit for one statement)");
}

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
