// quatcalc --serve, the protocol under the Jupyter kernel, through the real binary: one JSON
// request a line in, the --format json objects (with "id", "latex", "rendered") and an end marker
// per request out; variables persist; a bad line is answered and the next one still served.
#include <catch2/catch.hpp>

#include <signal.h>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::Completed;

namespace {

Completed serve(const std::string& requests) {
  return qc::test::run_process(qc::test::quatcalc_path(), {"--serve"}, requests, {"NO_COLOR=1"});
}

}  // namespace

TEST_CASE("serve: one reply a statement, with latex, then the end marker", "[serve]") {
  auto r = serve(R"j({"id": 1, "code": "q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])"})j" "\n");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(
      r.out ==
      R"j({"id": 1, "type": "vector", "text": "(1/2, 1/√2, 1/2)", )j"
      R"j("exact": true, "value": [0.5, 0.70710678118654757, 0.5], )j"
      R"j("latex": "\\left(\\frac{1}{2}, \\frac{1}{\\sqrt{2}}, \\frac{1}{2}\\right)"})j"
      "\n"
      R"j({"id": 1, "done": true, "errors": 0})j"
      "\n");
}

TEST_CASE("serve: errors carry line, column and the rendered caret, the statements after run", "[serve]") {
  auto r = serve(R"j({"id": "a", "code": "1 +\n inv(0*i)\n2"})j" "\n");
  CHECK(r.status == 0);
  CHECK(r.out ==
        R"j({"id": "a", "error": "the zero quaternion has no inverse", "source": "[1]", "line": 2, "column": 2, )j"
        R"j("rendered": "[1]:2:2: error: the zero quaternion has no inverse\n inv(0*i)\n ^~~~~~~~\n"})j" "\n"
        R"j({"id": "a", "type": "scalar", "text": "2", "exact": true, "value": 2, "latex": "2"})j" "\n"
        R"j({"id": "a", "done": true, "errors": 1})j" "\n");
}

TEST_CASE("serve: variables and functions persist across requests, each request is a source [N]", "[serve]") {
  auto r = serve(R"j({"id": 1, "code": "x = 3\nf(t) = t^2"})j" "\n"
                 R"j({"id": 2, "code": "f(x) + 1"})j" "\n"
                 R"j({"id": 3, "code": "y"})j" "\n");
  CHECK(r.out ==
        R"j({"id": 1, "done": true, "errors": 0})j" "\n"
        R"j({"id": 2, "type": "scalar", "text": "10", "exact": true, "value": 10, "latex": "10"})j" "\n"
        R"j({"id": 2, "done": true, "errors": 0})j" "\n"
        R"j({"id": 3, "error": "unknown name 'y'; give y a value first (y = 2), or declare it: sym y", )j"
        R"j("source": "[3]", "line": 1, "column": 1, )j"
        R"j("rendered": "[3]:1:1: error: unknown name 'y'; give y a value first (y = 2), or declare it: )j"
        R"j(sym y\ny\n^\n"})j" "\n"
        R"j({"id": 3, "done": true, "errors": 1})j" "\n");
}

TEST_CASE("serve: completion counts code points, as Jupyter does", "[serve]") {
  auto r = serve(R"j({"id": 1, "code": "rotation_axis = [0, 0, 1]"})j" "\n"
                 R"j({"id": 2, "complete": "√rotation_a", "cursor": 11})j" "\n"
                 R"j({"id": 3, "complete": "x = 1\nsle", "cursor": 9})j" "\n"
                 R"j({"id": 4, "complete": ":nota"})j" "\n");
  CHECK(r.out ==
        R"j({"id": 1, "done": true, "errors": 0})j" "\n"
        R"j({"id": 2, "matches": ["rotation_axis"], "cursor_start": 1, "cursor_end": 11})j" "\n"
        R"j({"id": 2, "done": true, "errors": 0})j" "\n"
        R"j({"id": 3, "matches": ["slerp("], "cursor_start": 6, "cursor_end": 9})j" "\n"
        R"j({"id": 3, "done": true, "errors": 0})j" "\n"
        R"j({"id": 4, "matches": [":notation "], "cursor_start": 0, "cursor_end": 5})j" "\n"
        R"j({"id": 4, "done": true, "errors": 0})j" "\n");
}

TEST_CASE("serve: completion of a name that starts with a Greek letter", "[serve]") {
  auto r = serve(R"j({"id": 1, "code": "θ1 = 1"})j" "\n"
                 R"j({"id": 2, "complete": "θ", "cursor": 1})j" "\n"
                 R"j({"id": 3, "complete": "2 + √θ", "cursor": 6})j" "\n");
  CHECK(r.out ==
        R"j({"id": 1, "done": true, "errors": 0})j" "\n"
        R"j({"id": 2, "matches": ["θ1"], "cursor_start": 0, "cursor_end": 1})j" "\n"
        R"j({"id": 2, "done": true, "errors": 0})j" "\n"
        R"j({"id": 3, "matches": ["θ1"], "cursor_start": 5, "cursor_end": 6})j" "\n"
        R"j({"id": 3, "done": true, "errors": 0})j" "\n");
}

TEST_CASE("serve: inspect is :help NAME", "[serve]") {
  auto r = serve(R"j({"id": 1, "inspect": "norm"})j" "\n" R"j({"id": 2, "inspect": "nosuch"})j" "\n");
  CHECK(r.out.rfind(R"j({"id": 1, "found": true, "help": "norm()j", 0) == 0);
  CHECK(r.out.find(R"j({"id": 2, "found": false, "help": ""})j" "\n" R"j({"id": 2, "done": true, "errors": 0})j") !=
        std::string::npos);
}

TEST_CASE("serve: a bad line is answered and the next one served", "[serve][robust]") {
  auto r = serve("not json\n"
                 R"j({"id": 7})j" "\n"
                 R"j({"id": 8, "code": 5})j" "\n"
                 R"j({"id": 9, "code": "1"} trailing)j" "\n"
                 R"j({"id": 10, "code": "\ud800"})j" "\n" +
                 std::string(10000, '[') + "\n"
                 "\n"
                 R"j({"id": 11, "code": "\u221a2 \/ 2"})j" "\n");
  CHECK(r.status == 0);
  CHECK(
      r.out ==
      R"j({"id": null, "error": "the request is not one JSON object: expected '{' at byte 1"})j"
      "\n"
      R"j({"id": null, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": 7, "error": "the request has none of \"code\", \"complete\" and \"inspect\" as a string"})j"
      "\n"
      R"j({"id": 7, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": 8, "error": "\"code\" must be a string"})j"
      "\n"
      R"j({"id": 8, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": 9, "error": "the request is not one JSON object: text after the object at byte 24"})j"
      "\n"
      R"j({"id": 9, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": 10, "error": "the request is not one JSON object: a lone surrogate at byte 27"})j"
      "\n"
      R"j({"id": 10, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": null, "error": "the request is not one JSON object: expected '{' at byte 1"})j"
      "\n"
      R"j({"id": null, "done": true, "errors": 1})j"
      "\n"
      R"j({"id": 11, "type": "scalar", "text": "1/√2", )j"
      R"j("exact": true, "value": 0.70710678118654757, "latex": "\\frac{1}{\\sqrt{2}}"})j"
      "\n"
      R"j({"id": 11, "done": true, "errors": 0})j"
      "\n");
}

TEST_CASE("serve: an id is echoed as written, and only a JSON value is one", "[serve][robust]") {
  auto r = serve(R"j({"id": -1.5e+3, "complete": "zzz"})j" "\n"
                 R"j({"id": 1-2, "code": "1"})j" "\n"
                 R"j({"id": 01, "code": "1"})j" "\n"
                 R"j({"id": [1, {"a": "}"}], "complete": "zzz"})j" "\n");
  CHECK(r.out ==
        R"j({"id": -1.5e+3, "matches": [], "cursor_start": 0, "cursor_end": 3})j" "\n"
        R"j({"id": -1.5e+3, "done": true, "errors": 0})j" "\n"
        // the id read before the fault is kept: 1 of 1-2, 0 of 01
        R"j({"id": 1, "error": "the request is not one JSON object: expected '}' at byte 9"})j" "\n"
        R"j({"id": 1, "done": true, "errors": 1})j" "\n"
        R"j({"id": 0, "error": "the request is not one JSON object: expected '}' at byte 9"})j" "\n"
        R"j({"id": 0, "done": true, "errors": 1})j" "\n"
        R"j({"id": [1, {"a": "}"}], "matches": [], "cursor_start": 0, "cursor_end": 3})j" "\n"
        R"j({"id": [1, {"a": "}"}], "done": true, "errors": 0})j" "\n");
}

TEST_CASE("serve: :format cannot turn the answers into text", "[serve]") {
  auto r = serve(R"j({"id": 1, "code": ":format ascii\n√2\n:help"})j" "\n");
  CHECK(
      r.out.rfind(
          R"j({"id": 1, "type": "scalar", "text": "√2", )j"
          R"j("exact": true, "value": 1.4142135623730951, "latex": "\\sqrt{2}"})j"
          "\n"
          R"j({"id": 1, "text": )j",
          0) == 0);
}

TEST_CASE("serve: the options of a run apply, and -e or FILE is a usage error", "[serve]") {
  auto r = qc::test::run_process(qc::test::quatcalc_path(), {"--serve", "--notation", "sum"},
                                 R"j({"id": 1, "code": "rot([0, 0, 1], π/2)"})j" "\n");
  CHECK(r.out.rfind(R"j({"id": 1, "type": "quaternion", "text": "1/√2 + 1/√2 k", )j", 0) == 0);
  r = qc::test::run_process(qc::test::quatcalc_path(), {"--serve", "-e", "1"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("--serve reads its requests from standard input") != std::string::npos);
}

// One long operation: the 79th power of an exact quaternion of π and square roots, kept exact by
// :exact strict past the budget, computed by one call of the algebra (0.7 s of CPU in a Release
// build, as long under the sanitizers, which do not slow the number library). SIGINT is sent once
// the statement has used 2 clock ticks (20 ms) of CPU, 35 times less: it is then inside the power,
// however fast or loaded the machine.
constexpr const char* k_long_power = "b^79";
constexpr const char* k_base = ":exact strict; b = (π, [1, √2, √3]) / (π+√3, [π, √7, √5])";

TEST_CASE("serve: SIGINT during a statement's one long operation fails it, and the rest is not run and counted",
          "[serve][interrupt]") {
  qc::test::TempDir home;
  qc::test::Terminal server(qc::test::quatcalc_path(), {"--serve"}, home.path());
  server.send(std::string(R"j({"id": 0, "code": ")j") + k_base + R"j("})j" "\n");
  server.expect(R"j({"id": 0, "done": true, "errors": 0})j");
  server.send(std::string(R"j({"id": 1, "code": "1; x = )j") + k_long_power + R"j(; 5\n6"})j" "\n");
  server.expect(R"j({"id": 1, "type": "scalar", "text": "1")j");
  server.expect_cpu(server.cpu_ticks(), 2);
  ::kill(server.pid(), SIGINT);
  server.expect(R"j({"id": 1, "error": "interrupted", "source": "[2]", "line": 1, "column": 4, )j",
                std::chrono::seconds(300));
  server.expect(R"j({"id": 1, "error": "not run: the entry was interrupted before this statement", )j"
                R"j("source": "[2]", "line": 1, "column": 14, )j");
  server.expect(R"j({"id": 1, "error": "not run: the entry was interrupted before this statement", )j"
                R"j("source": "[2]", "line": 2, "column": 1, )j");
  server.expect(R"j({"id": 1, "done": true, "errors": 3})j");
  // the assignment did not happen, and the next request runs as usual
  server.send(R"j({"id": 2, "code": "x"})j" "\n");
  server.expect(R"j({"id": 2, "error": "unknown name 'x')j");
  server.expect(R"j({"id": 2, "done": true, "errors": 1})j");
  server.send(R"j({"id": 3, "code": "2+2"})j" "\n");
  server.expect(R"j({"id": 3, "type": "scalar", "text": "4")j");
}
