// Lessons as a teacher runs them: `quatcalc --lesson NAME` on a real pseudo-terminal waits for
// Enter between statements; with stdin not a terminal it runs straight through; :lesson in the
// REPL; and the --steps, --cost and JSON output of the real binary.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::run_process;
using qc::test::TempDir;
using qc::test::Terminal;

namespace {

const std::string k_prompt = "-- Enter: next statement, q: stop, or a statement to run --";
const std::string k_erase = "\x1b[1A\r\x1b[K";  // the prompt's line, once answered

}  // namespace

TEST_CASE("lessons: --lesson on a terminal waits for Enter between statements", "[teaching][terminal]") {
  TempDir home;
  Terminal t(qc::test::quatcalc_path(), {"--lesson", "multiplication-table"}, home.path());
  t.expect("# The multiplication table of 1, i, j, k");
  // the table, drawn
  t.expect("#      i  │  i   −1    k   −j\r\n");
  t.expect("> :notation sum\r\n");
  t.expect(k_prompt);
  t.send("\r");
  t.expect(k_erase);
  t.expect("> i * i\r\n-1\r\n");
  t.expect(k_prompt);
  // the program is blocked reading the Enter: the next statement has not been shown
  CHECK(t.unmatched().find("j * j") == std::string_view::npos);
  t.send("\r");
  t.expect(k_erase);
  t.expect("> j * j\r\n-1\r\n");
  t.expect(k_prompt);
  CHECK(t.unmatched().find("k * k") == std::string_view::npos);
  // a statement typed at the pause runs (i j i = k i = j), shown as the lesson's are; then the
  // lesson goes on
  t.send("i * j * i\r");
  t.expect(k_erase);
  t.expect("> i * j * i\r\nj\r\n");
  t.expect("> k * k\r\n-1\r\n");
  t.expect(k_prompt);
  t.send("\r");
  // in sum notation, i j = k as the table has it
  t.expect("> i * j\r\nk\r\n");
  t.expect(k_prompt);
  // q stops the lesson, with status 0 (no statement failed)
  t.send("q\r");
  CHECK(t.wait_exit() == 0);
  CHECK(t.screen().find("> j * k") == std::string::npos);
}

TEST_CASE("lessons: --lesson with stdin not a terminal runs straight through", "[teaching]") {
  auto r = run_process(qc::test::quatcalc_path(), {"--lesson", "multiplication-table"}, "", {"NO_COLOR=1"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find(k_prompt) == std::string::npos);
  CHECK(r.out.rfind("# The multiplication table", 0) == 0);
  CHECK(r.out.find("> i * i\n-1\n> j * j\n-1\n") != std::string::npos);
  CHECK(r.out.find("> i * j\nk\n") != std::string::npos);
  // the last statement, 2 (v × u) with v × u = (2, 3, 4) × (6, 7, 8) = (−4, 8, −4)
  const std::string last = "> 2 * ([2, 3, 4] × [6, 7, 8])\n(-8, 16, -8)\n";
  REQUIRE(r.out.size() > last.size());
  CHECK(r.out.substr(r.out.size() - last.size()) == last);
  CHECK(r.out.find("# expect") == std::string::npos);
  // under --steps the lesson shows its derivations too
  auto s = run_process(qc::test::quatcalc_path(), {"--lesson", "rotation", "--steps"}, "", {"NO_COLOR=1"});
  CHECK(s.status == 0);
  // the lesson has a v of its own, so the product's letters are a₁, v₁, a₂, v₂
  CHECK(s.out.find("> q * x * inv(q)\n  1. q = (a₁, v₁) = (1/√2, (1/2, 0, 1/2))\n") != std::string::npos);
  CHECK(s.out.find(
            "  17. q * x * inv(q) = (a₁, v₁)(a₂, v₂) = (a₁ a₂ - ⟨v₁, v₂⟩, a₁ v₂ + a₂ v₁ + v₁ × v₂) = (0, (1/2, 1/√2, "
            "1/2))\n(0, (1/2, 1/√2, 1/2))\n") !=
        std::string::npos);
  // an unknown lesson is a usage error that lists the lessons
  auto bad = run_process(qc::test::quatcalc_path(), {"--lesson", "nonsense"}, "", {"NO_COLOR=1"});
  CHECK(bad.status == 2);
  CHECK(bad.err.find("quatcalc: --lesson: no lesson 'nonsense'; the lessons are advantages, double-cover,") == 0);
  CHECK(bad.err.find(", or a FILE.qc of your own\n") != std::string::npos);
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
  CHECK(t.out == "  1. v × u = (v₂u₃ - v₃u₂, v₃u₁ - v₁u₃, v₁u₂ - v₂u₁) = (0, 0, 1)\n(0, 0, 1)\ncost: 6 mul, 3 add\n");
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

TEST_CASE("lessons: a teacher's own FILE.qc by --lesson and :lesson, and :load FILE", "[teaching][terminal]") {
  TempDir home;
  const std::string lesson = home.path() + "/my-lecture.qc";
  {
    std::ofstream f(lesson);
    f << "# My lecture\nq = rot([0, 0, 1], π/2)   # expect: nothing\nq * q\n";
  }
  // straight through with stdin not a terminal: q q = rot(z, π) = (0, (0, 0, 1))
  auto r = run_process(qc::test::quatcalc_path(), {"--lesson", lesson}, "", {"NO_COLOR=1"});
  CHECK(r.status == 0);
  CHECK(r.out == "# My lecture\n> q = rot([0, 0, 1], π/2)\n> q * q\n(0, (0, 0, 1))\n");
  auto missing = run_process(qc::test::quatcalc_path(), {"--lesson", home.path() + "/none.qc"}, "", {"NO_COLOR=1"});
  CHECK(missing.status == 2);
  CHECK(missing.err == "quatcalc: cannot read '" + home.path() + "/none.qc': No such file or directory\n");
  // in the REPL: :lesson FILE waits for Enter; :load FILE runs it as a script, its names stay
  const std::string defs = home.path() + "/defs.qc";
  {
    std::ofstream f(defs);
    f << "# definitions\nh = (1, [1, 1, 1]) / 2\nf(x) = x * x\n";
  }
  Terminal t(qc::test::quatcalc_path(), {}, home.path());
  t.expect("> ");
  t.send(":lesson " + lesson + "\r");
  t.expect("> q = rot([0, 0, 1], π/2)\r\n");
  t.expect(k_prompt);
  t.send("\r");
  t.expect("> q * q\r\n(0, (0, 0, 1))\r\n");
  t.expect("> ");
  t.send(":load " + defs + "\r");
  t.expect("> ");
  // h = (1 + i + j + k)/2: h² = (1/4)(1 − 3, 2(1, 1, 1)) = (−1/2, (1/2, 1/2, 1/2))
  t.send("f(h)\r");
  t.expect("(-1/2, (1/2, 1/2, 1/2))\r\n> ");
  t.send(":load " + home.path() + "/none.qc\r");
  t.expect("error: cannot read '" + home.path() + "/none.qc': No such file or directory");
  t.send(":quit\r");
  CHECK(t.wait_exit() == 0);
}

TEST_CASE("lessons: a file that loads itself stops at the nesting limit", "[teaching]") {
  TempDir home;
  const std::string self = home.path() + "/self.qc";
  {
    std::ofstream f(self);
    f << ":load " << self << "\n";
  }
  auto r = run_process(qc::test::quatcalc_path(), {self}, "", {"NO_COLOR=1"});
  CHECK(r.status == 1);
  CHECK(r.err.find("error: files nest at most 16 deep (does '" + self + "' load itself?)") != std::string::npos);
}
