// Lessons as a teacher runs them: `quatcalc --lesson NAME` on a real pseudo-terminal waits for
// Enter between statements; with stdin not a terminal it runs straight through; :lesson in the
// REPL; and the --steps, --cost and JSON output of the real binary.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::run_process;
using qc::test::TempDir;
using qc::test::Terminal;

namespace {

const std::string k_prompt = "-- Enter: next statement, q: stop --";

}  // namespace

TEST_CASE("lessons: --lesson on a terminal waits for Enter between statements", "[teaching][terminal]") {
  TempDir home;
  Terminal t(qc::test::quatcalc_path(), {"--lesson", "multiplication-table"}, home.path());
  t.expect("# The multiplication table of 1, i, j, k");
  t.expect("> i * i\r\n(-1, (0, 0, 0))\r\n");
  t.expect(k_prompt);
  // the program is blocked reading the Enter: the next statement has not been shown
  CHECK(t.unmatched().find("j * j") == std::string_view::npos);
  t.send("\r");
  t.expect("> j * j\r\n(-1, (0, 0, 0))\r\n");
  t.expect(k_prompt);
  CHECK(t.unmatched().find("k * k") == std::string_view::npos);
  t.send("\r");
  t.expect("> k * k\r\n(-1, (0, 0, 0))\r\n");
  t.expect(k_prompt);
  // q stops the lesson, with status 0 (no statement failed)
  t.send("q\r");
  CHECK(t.wait_exit() == 0);
  CHECK(t.screen().find("> i * j") == std::string::npos);
}

TEST_CASE("lessons: --lesson with stdin not a terminal runs straight through", "[teaching]") {
  auto r = run_process(qc::test::quatcalc_path(), {"--lesson", "multiplication-table"}, "", {"NO_COLOR=1"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find(k_prompt) == std::string::npos);
  CHECK(r.out.rfind("# The multiplication table", 0) == 0);
  CHECK(r.out.find("> i * i\n(-1, (0, 0, 0))\n> j * j\n(-1, (0, 0, 0))\n") != std::string::npos);
  // the last statement, 2 (v × u) with v × u = (2, 3, 4) × (6, 7, 8) = (−4, 8, −4)
  const std::string last = "> 2 * ([2, 3, 4] × [6, 7, 8])\n(-8, 16, -8)\n";
  REQUIRE(r.out.size() > last.size());
  CHECK(r.out.substr(r.out.size() - last.size()) == last);
  CHECK(r.out.find("# expect") == std::string::npos);
  // under --steps the lesson shows its derivations too
  auto s = run_process(qc::test::quatcalc_path(), {"--lesson", "rotation", "--steps"}, "", {"NO_COLOR=1"});
  CHECK(s.status == 0);
  CHECK(s.out.find("> q * x * inv(q)\n  1. (a, v) = (1/√2, (1/2, 0, 1/2))\n") != std::string::npos);
  CHECK(s.out.find(
            "  17. (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u) = (0, (1/2, 1/√2, 1/2))\n(0, (1/2, 1/√2, 1/2))\n") !=
        std::string::npos);
  // an unknown lesson is a usage error that lists the lessons
  auto bad = run_process(qc::test::quatcalc_path(), {"--lesson", "nonsense"}, "", {"NO_COLOR=1"});
  CHECK(bad.status == 2);
  CHECK(bad.err.find("quatcalc: --lesson: nonsense not in {advantages,double-cover,") == 0);
}

TEST_CASE("lessons: :lesson in the REPL waits for Enter, and the session goes on after it", "[teaching][terminal]") {
  TempDir home;
  Terminal t(qc::test::quatcalc_path(), {}, home.path());
  t.expect("> ");
  t.send(":lesson double-cover");
  t.expect(":lesson double-cover");
  t.send("\r");
  t.expect("> a = rot([0, 0, 1], π/2)\r\n");
  t.expect(k_prompt);
  t.send("\r");
  t.expect("> b = rot([1, 0, 0], π/2)\r\n");
  t.expect(k_prompt);
  t.send("q\r");
  t.expect("> ");
  // the lesson's variables are the session's
  t.send("a * b\r");
  t.expect("(1/2, (1/2, 1/2, 1/2))\r\n> ");
  t.send(":quit\r");
  CHECK(t.wait_exit() == 0);
}

TEST_CASE("output: --steps and --cost in JSON: a steps array first, a cost object last", "[teaching]") {
  auto r = run_process(qc::test::quatcalc_path(), {"--format", "json", "--steps", "--cost", "-e", "i * j"}, "",
                       {"NO_COLOR=1"});
  CHECK(r.status == 0);
  CHECK(r.out ==
        "{\"steps\": [{\"formula\": \"i j (multiplication table)\", \"value\": {\"type\": \"quaternion\", \"text\": "
        "\"(0, (0, 0, 1))\", \"exact\": true, \"value\": [0, 0, 0, 1]}}], \"type\": \"quaternion\", \"text\": "
        "\"(0, (0, 0, 1))\", \"exact\": true, \"value\": [0, 0, 0, 1], \"index\": 1, \"cost\": {\"mul\": 16, \"add\": "
        "12, "
        "\"div\": "
        "0, \"sqrt\": 0, \"trig\": 0}}\n");
  // an assignment shows its steps and cost under its name
  auto a =
      run_process(qc::test::quatcalc_path(), {"--format", "json", "--cost", "-e", "p = i * j"}, "", {"NO_COLOR=1"});
  CHECK(a.out == "{\"name\": \"p\", \"cost\": {\"mul\": 16, \"add\": 12, \"div\": 0, \"sqrt\": 0, \"trig\": 0}}\n");
  // a user function's steps carry their depth
  auto f = run_process(qc::test::quatcalc_path(), {"--format", "json", "--steps", "-e", "f(x) = x * j; f(i)"}, "",
                       {"NO_COLOR=1"});
  CHECK(f.out.find("{\"formula\": \"f(x)\", \"value\": null}, {\"formula\": \"i j (multiplication table)\", ") !=
        std::string::npos);
  CHECK(f.out.find("\"depth\": 1}") != std::string::npos);
  // text: steps before the value, the cost after it
  auto t = run_process(qc::test::quatcalc_path(), {"--steps", "--cost", "-e", "cross([1, 0, 0], [0, 1, 0])"}, "",
                       {"NO_COLOR=1"});
  CHECK(t.out == "  1. v × u = (v₂u₃ − v₃u₂, v₃u₁ − v₁u₃, v₁u₂ − v₂u₁) = (0, 0, 1)\n(0, 0, 1)\ncost: 6 mul, 3 add\n");
}

TEST_CASE("output: --format ascii spells every step of every lesson in ASCII", "[teaching]") {
  std::size_t lessons = 0;
  for (const auto& entry : std::filesystem::directory_iterator(qc::test::source_dir() + "/examples/lessons")) {
    if (entry.path().extension() != ".qc") continue;
    ++lessons;
    INFO(entry.path().string());
    auto r = run_process(qc::test::quatcalc_path(), {"--format", "ascii", "--steps", "--cost", entry.path().string()},
                         "", {"NO_COLOR=1"});
    CHECK(r.status == 0);
    CHECK(r.out.find("  1. ") != std::string::npos);
    bool ascii = std::all_of(r.out.begin(), r.out.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
    CHECK(ascii);
    CHECK(r.out.find('?') == std::string::npos);  // no glyph without a spelling
  }
  CHECK(lessons >= 7);
}
