// The REPL loop over a plain stream (`quatcalc --interactive` with stdin a pipe, as `lua -i` is
// tested): prompts, continuation, results and errors as in script mode, end of input, :quit.
#include <catch2/catch.hpp>

#include <filesystem>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::Completed;
using qc::test::TempDir;

namespace {

Completed interactive(const TempDir& home, const std::string& input) {
  return qc::test::run_process(qc::test::quatcalc_path(), {"--interactive"}, input,
                               {"NO_COLOR=1", "HOME=" + home.path(), "XDG_STATE_HOME=" + home.path() + "/state"}, 30);
}

}  // namespace

TEST_CASE("the plain stream (--interactive): prompts, continuation, values on stdout, errors on stderr",
          "[repl][stream]") {
  TempDir home;
  Completed r = interactive(home, "x = 2\n(x +\n[1,\n2, 3])\nfoo\nx\n");
  CHECK(r.status == 0);
  CHECK(r.out == "> > ... ... (2, (1, 2, 3))\n> > 2\n> \n");
  // diagnostics name the entry: foo is the third
  CHECK(r.err == "[3]:1:1: error: unknown name 'foo'\nfoo\n^~~\n");
  CHECK(!std::filesystem::exists(home.path() + "/state"));  // the plain stream keeps no history
}

TEST_CASE("the plain stream (--interactive) prints what script mode prints", "[repl][stream]") {
  TempDir home;
  std::string script = "q = rot([1/√2, 0, 1/√2], π/2); q; R(q, [1, 0, 0])\n:notation sum\nq\n:vars\n";
  Completed expected = qc::test::run_process(qc::test::quatcalc_path(), {}, script, {"NO_COLOR=1"});
  REQUIRE(expected.status == 0);
  Completed r = interactive(home, script);
  CHECK(r.status == 0);
  std::string out = r.out;
  // the prompts are "> " before each line read, and a newline at the end of input
  for (std::size_t at; (at = out.find("> ")) != std::string::npos;) out.erase(at, 2);
  REQUIRE(!out.empty());
  CHECK(out.substr(0, out.size() - 1) == expected.out);
  CHECK(r.err == expected.err);
}

TEST_CASE("the plain stream (--interactive): end of input inside a bracket reports it, a last line needs no newline",
          "[repl][stream]") {
  TempDir home;
  Completed r = interactive(home, "(1 +\n");
  CHECK(r.status == 0);
  CHECK(r.out == "> ... \n");
  CHECK(r.err.find("[1]:1:5: error: expected") != std::string::npos);
  r = interactive(home, "1 + 1");
  CHECK(r.out == "> 2\n> \n");
  r = interactive(home, "");
  CHECK(r.out == "> \n");
}

TEST_CASE("the plain stream (--interactive): a line ending in an operator continues, a blank entry has no number",
          "[repl][stream]") {
  TempDir home;
  Completed r = interactive(home, "\n2 *\n\n  3\nnope\n");
  CHECK(r.status == 0);
  CHECK(r.out == "> > ... ... 6\n> > \n");
  CHECK(r.err == "[2]:1:1: error: unknown name 'nope'\nnope\n^~~~\n");
}

TEST_CASE("the plain stream (--interactive): no banner when standard input is not a terminal", "[repl][stream]") {
  TempDir home;
  Completed r = interactive(home, "1\n");
  CHECK(r.out == "> 1\n> \n");
}

TEST_CASE("the plain stream (--interactive): :quit ends the session and the rest is not read", "[repl][stream]") {
  TempDir home;
  Completed r = interactive(home, "1\n:quit\n2\n");
  CHECK(r.status == 0);
  CHECK(r.out == "> 1\n> ");
  CHECK(r.err.empty());
}
