// The REPL as a person meets it: the real quatcalc on a pseudo-terminal, typed at key by key —
// results and errors, recall of a past session's entries, Tab, continued brackets, Ctrl-C while
// typing and while evaluating, Ctrl-D and :quit, the history file, --no-history, the prompt's color.
//
// Keys go in only once the output they answer has shown up (readline would otherwise see type-ahead,
// and the terminal driver drops what is queued when Ctrl-C arrives), so no test depends on timing.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::TempDir;
using qc::test::Terminal;

namespace {

std::string history_path(const TempDir& home) { return home.path() + "/state/quatcalc/history"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// quatcalc on a terminal, at its first prompt.
struct Repl {
  explicit Repl(const TempDir& home, const std::vector<std::string>& args = {},
                const std::vector<std::string>& env = {})
      : terminal(qc::test::quatcalc_path(), args, home.path(), env) {
    terminal.expect("> ");
  }

  // Types a line and waits for readline to show it back, then presses Enter.
  void enter(const std::string& line) {
    terminal.send(line);
    terminal.expect(line);
    terminal.send("\r");
    terminal.expect("\r\n");
  }

  Terminal terminal;
};

// a_n(x) = 4^n x, computed by 4^n calls of a0. a20 of a 3×3 matrix of square roots reaches the
// statement's step limit (max_eval_steps) only after seconds of work (4 s in a Release build),
// far longer than a test takes to press Ctrl-C. Every line fits the 80 columns of the terminal,
// where readline echoes it as typed.
std::vector<std::string> slow_definitions() {
  std::vector<std::string> lines{"m = [[√2, √3, √5], [√7, √11, √13], [√17, √19, √23]]", "a0(x) = x"};
  for (int n = 1; n <= 20; ++n) {
    std::string line = "a";
    line.append(std::to_string(n)).append("(x) = ");
    for (int term = 0; term < 4; ++term) line.append(term ? " + a" : "a").append(std::to_string(n - 1)).append("(x)");
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("an expression prints its result as script mode does", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])");
  repl.terminal.expect("(1/2, 1/√2, 1/2)\r\n> ");
  repl.enter("2i * 3j");
  auto script = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "2i * 3j"}, {}, {"NO_COLOR=1"});
  REQUIRE(script.status == 0);
  std::string value = script.out.substr(0, script.out.size() - 1);
  repl.terminal.expect(value + "\r\n> ");
  repl.enter(":quit");
  CHECK(repl.terminal.wait_exit() == 0);
}

TEST_CASE("an error shows its caret and the session keeps its variables", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("y = 4");
  repl.terminal.expect("> ");
  repl.enter("1/0 + y");
  repl.terminal.expect("[2]:1:3: error: division by zero\r\n1/0 + y\r\n  ^\r\n> ");
  repl.enter("y + 1");
  repl.terminal.expect("5\r\n> ");
}

TEST_CASE("an open bracket continues the entry under '... '", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("x = 2");
  repl.terminal.expect("> ");
  repl.enter("(x +");
  repl.terminal.expect("... ");
  repl.enter("[1,");
  repl.terminal.expect("... ");
  repl.enter("2, 3])");
  repl.terminal.expect("(2, (1, 2, 3))\r\n> ");
  CHECK(read_text(history_path(home)) == "x = 2\n(x +\\n[1,\\n2, 3])\n");
}

TEST_CASE("Up recalls the entries of an earlier session, continued ones whole", "[repl][terminal]") {
  TempDir home;
  {
    Repl first(home);
    first.enter("11 * 3");
    first.terminal.expect("33\r\n> ");
    first.enter("(1 +");
    first.terminal.expect("... ");
    first.enter("2)");
    first.terminal.expect("3\r\n> ");
    first.enter("z = 7");
    first.terminal.expect("> ");
    first.terminal.send("\x04");
    REQUIRE(first.terminal.wait_exit() == 0);
  }
  Repl second(home);
  second.terminal.send("\x1b[A");
  second.terminal.expect("z = 7");
  second.terminal.send("\x1b[A");
  second.terminal.expect("(1 +");  // TERM=dumb shows the entry's newline as ^J
  second.terminal.expect("2)");
  second.terminal.send("\x1b[A");
  second.terminal.expect("11 * 3");
  second.terminal.send("\r");
  second.terminal.expect("\r\n33\r\n> ");
  second.terminal.send("\x1b[A\x1b[A\x1b[A");  // past the 11 * 3 just entered, and z = 7
  second.terminal.expect("2)");
  second.terminal.send("\r");
  second.terminal.expect("\r\n3\r\n> ");
  second.terminal.send("\x04");
  CHECK(second.terminal.wait_exit() == 0);
  CHECK(read_text(history_path(home)) == "11 * 3\n(1 +\\n2)\nz = 7\n11 * 3\n(1 +\\n2)\n");
}

TEST_CASE("the history file gets each entry once, without blank lines or repeats", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  for (const char* line : {"1 + 1", "1 + 1", "", "   ", "2", "1 + 1", "foo(", ")"}) {
    repl.enter(line);
    repl.terminal.expect(std::string(line) == "foo(" ? "... " : "> ");
  }
  // written as each entry is accepted, so the file is complete while the session still runs
  CHECK(read_text(history_path(home)) == "1 + 1\n2\n1 + 1\nfoo(\\n)\n");
  CHECK((std::filesystem::status(history_path(home)).permissions() & std::filesystem::perms::others_read) ==
        std::filesystem::perms::none);
  repl.terminal.send("\x04");
  CHECK(repl.terminal.wait_exit() == 0);
}

TEST_CASE("with --no-history the history file is neither read nor written", "[repl][terminal]") {
  TempDir home;
  SECTION("an existing file is not read and stays as it was") {
    std::filesystem::create_directories(home.path() + "/state/quatcalc");
    std::ofstream(history_path(home)) << "123 + 1\n";
    Repl repl(home, {"--no-history"});
    repl.terminal.send("\x1b[A");  // nothing to recall: the line stays empty
    repl.terminal.send("\r");
    repl.terminal.expect("\r\n> ");
    repl.enter("5");
    repl.terminal.expect("5\r\n> ");
    repl.terminal.send("\x04");
    CHECK(repl.terminal.wait_exit() == 0);
    CHECK(repl.terminal.screen().find("124") == std::string::npos);
    CHECK(repl.terminal.screen().find("123") == std::string::npos);
    CHECK(read_text(history_path(home)) == "123 + 1\n");
  }
  SECTION("no file or directory is created") {
    Repl repl(home, {"--no-history"});
    repl.enter("6");
    repl.terminal.expect("6\r\n> ");
    repl.enter(":quit");
    CHECK(repl.terminal.wait_exit() == 0);
    CHECK(!std::filesystem::exists(home.path() + "/state"));
    CHECK(!std::filesystem::exists(home.path() + "/.local"));
  }
}

TEST_CASE("the history defaults to ~/.local/state/quatcalc/history", "[repl][terminal]") {
  TempDir home;
  Repl repl(home, {}, {"XDG_STATE_HOME"});
  repl.enter("8");
  repl.terminal.expect("8\r\n> ");
  repl.enter(":quit");
  CHECK(repl.terminal.wait_exit() == 0);
  CHECK(read_text(home.path() + "/.local/state/quatcalc/history") == "8\n:quit\n");
}

TEST_CASE("Tab completes functions with '(', variables, and :commands", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  SECTION("a built-in function") {
    repl.terminal.send("un");
    repl.terminal.expect("un");
    repl.terminal.send("\t");
    repl.terminal.expect("it(");
    repl.enter("[3, 4, 0])");
    repl.terminal.expect("(3/5, 4/5, 0)\r\n> ");
  }
  SECTION("a user function") {
    repl.enter("double(x) = 2x");
    repl.terminal.expect("> ");
    repl.terminal.send("dou\t");
    repl.terminal.expect("double(");
    repl.enter("21)");
    repl.terminal.expect("42\r\n> ");
  }
  SECTION("a variable inside a call and after √: no bracket added") {
    repl.enter("width = 3");
    repl.terminal.expect("> ");
    repl.terminal.send("[1, wi\t");
    repl.terminal.expect("width");
    repl.terminal.send(", √wi\t");
    repl.terminal.expect("√width");
    repl.enter("]");
    repl.terminal.expect("(1, 3, √3)\r\n> ");
  }
  SECTION("an ambiguous prefix lists the candidates: rot([0,0,1], p") {
    repl.terminal.send("rot([0,0,1], p");
    repl.terminal.expect("p");
    repl.terminal.send("\t\t");
    repl.terminal.expect("pi");
    repl.terminal.expect("point");
    repl.terminal.expect("> rot([0,0,1], p");
    repl.enter("i)");
    repl.terminal.expect("(0, (0, 0, 1))\r\n> ");
  }
  SECTION("a name that starts with a Greek letter") {
    repl.enter("θ1x = 5");
    repl.terminal.expect("> ");
    repl.terminal.send("2θ\t");
    repl.terminal.expect("2θ1x");
    repl.enter("");
    repl.terminal.expect("10\r\n> ");
  }
  SECTION("\\theta and q\\bar become their characters") {
    repl.enter("q = 1 + i");
    repl.terminal.expect("> ");
    repl.terminal.send("\\the\t");
    repl.terminal.expect("\\theta");
    repl.terminal.send("\t");
    repl.terminal.expect("θ");
    repl.terminal.send(" = 2; q\\bar\t");
    repl.terminal.expect("\u0304");  // readline redraws from the q, which stays
    repl.enter("");
    repl.terminal.expect("(1, (-1, 0, 0))\r\n> ");
  }
  SECTION("a :command after a leading ':'") {
    repl.terminal.send(":qu\t");
    repl.terminal.expect(":quit ");
    repl.terminal.send("\r");
    CHECK(repl.terminal.wait_exit() == 0);
  }
}

TEST_CASE("Ctrl-C while typing discards the entry and the session goes on", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("v = 9");
  repl.terminal.expect("> ");
  SECTION("a line") {
    repl.terminal.send("1 + 2");
    repl.terminal.expect("1 + 2");
    repl.terminal.send("\x03");
  }
  SECTION("a continued entry") {
    repl.enter("(1 +");
    repl.terminal.expect("... ");
    repl.terminal.send("2");
    repl.terminal.expect("2");
    repl.terminal.send("\x03");
  }
  repl.terminal.expect("\r\n> ");  // a fresh primary prompt, not "... "
  repl.enter("v");
  repl.terminal.expect("9\r\n> ");
  CHECK(repl.terminal.screen().find("3\r\n") == std::string::npos);
  CHECK(read_text(history_path(home)) == "v = 9\nv\n");
}

TEST_CASE("Ctrl-C during an evaluation stops it with 'interrupted' and the session goes on", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  for (const std::string& line : slow_definitions()) {
    repl.enter(line);
    repl.terminal.expect("> ");
  }
  repl.enter("a20(m)");
  repl.terminal.expect_canonical_mode();  // readline has handed the line over: a20(m) is running
  repl.terminal.send("\x03");
  repl.terminal.expect("interrupted\r\na20(m)\r\n^~~~~~\r\n> ");
  repl.enter("a3(1)");
  repl.terminal.expect("64\r\n> ");
  repl.terminal.send("\x04");
  CHECK(repl.terminal.wait_exit() == 0);
}

// Ctrl-C while the entry's assignment is inside its one long operation (the 79th power of an exact
// quaternion under :exact strict, which keeps it exact past the budget: 0.7 s of CPU in one call
// into the algebra; Ctrl-C goes once the entry has used 2 clock ticks, 20 ms, of CPU after the value
// before it showed): the statement fails with "interrupted" at its span, x is not assigned, and the
// statement after it is reported as not run.
TEST_CASE("Ctrl-C during a statement's one long operation fails it, and the rest of the entry is not run",
          "[repl][terminal][interrupt]") {
  TempDir home;
  Repl repl(home);
  repl.enter(":exact strict; b = (π, [1, √2, √3]) / (π+√3, [π, √7, √5])");
  repl.terminal.expect("> ");
  const std::string entry = "1; x = b^79; 5";
  repl.enter(entry);
  repl.terminal.expect("1\r\n");
  repl.terminal.expect_cpu(repl.terminal.cpu_ticks(), 2);
  repl.terminal.send("\x03");
  repl.terminal.expect("[2]:1:4: error: interrupted\r\n" + entry + "\r\n   ^~~~~~~~\r\n", std::chrono::seconds(300));
  repl.terminal.expect("[2]:1:14: error: not run: the entry was interrupted before this statement\r\n");
  repl.terminal.expect("> ");
  CHECK(repl.terminal.unmatched().find("5\r\n") == std::string::npos);
  repl.enter("x");
  repl.terminal.expect("error: unknown name 'x'");
  repl.terminal.expect("> ");
  repl.enter("2+2");
  repl.terminal.expect("4\r\n> ");
  repl.terminal.send("\x04");
  CHECK(repl.terminal.wait_exit() == 0);
}

TEST_CASE("Ctrl-D on an empty line and :quit end the session with status 0", "[repl][terminal]") {
  TempDir home;
  SECTION("Ctrl-D") {
    Repl repl(home);
    repl.enter("1");
    repl.terminal.expect("1\r\n> ");
    repl.terminal.send("\x04");
    CHECK(repl.terminal.wait_exit() == 0);
  }
  SECTION("Ctrl-D under the continuation prompt cancels the entry, and the session goes on") {
    Repl repl(home);
    repl.enter("v = 9");
    repl.terminal.expect("> ");
    repl.enter("(v +");
    repl.terminal.expect("... ");
    repl.terminal.send("\x04");
    repl.terminal.expect("\r\n> ");  // a fresh primary prompt
    repl.enter("v");
    repl.terminal.expect("9\r\n> ");
    CHECK(repl.terminal.screen().find("error") == std::string::npos);
    CHECK(read_text(history_path(home)) == "v = 9\nv\n");
    repl.terminal.send("\x04");  // on an empty first line it leaves
    CHECK(repl.terminal.wait_exit() == 0);
  }
  SECTION(":quit, after an error") {
    Repl repl(home);
    repl.enter("nope");
    repl.terminal.expect("error: unknown name 'nope'");
    repl.enter(":quit");
    CHECK(repl.terminal.wait_exit() == 0);
  }
}

TEST_CASE("the prompt is bold only when color is wanted", "[repl][terminal]") {
  TempDir home;
  SECTION("NO_COLOR unset") {
    Terminal t(qc::test::quatcalc_path(), {}, home.path(), {"NO_COLOR"});
    t.expect("\x1b[1m> \x1b[0m");
  }
  SECTION("NO_COLOR=1") {
    Repl repl(home);
    repl.enter("1");
    repl.terminal.expect("1\r\n> ");
    CHECK(repl.terminal.screen().find('\x1b') == std::string::npos);
  }
}

TEST_CASE("readline writes no bracketed-paste escapes, on a terminal that has them", "[repl][terminal]") {
  TempDir home;
  Repl repl(home, {}, {"TERM=xterm"});
  repl.enter("1 + 1");
  repl.terminal.expect("2\r\n> ");
  repl.enter(":quit");
  CHECK(repl.terminal.wait_exit() == 0);
  CHECK(repl.terminal.screen().find("\x1b[?2004") == std::string::npos);
}

TEST_CASE("SIGTERM while reading gives the terminal back before the program ends by it", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.terminal.send("1");
  repl.terminal.expect("1");
  REQUIRE(!repl.terminal.canonical_mode());  // readline's own mode
  ::kill(repl.terminal.pid(), SIGTERM);
  CHECK(repl.terminal.wait_exit() == 128 + SIGTERM);
  CHECK(repl.terminal.canonical_mode());
}

TEST_CASE("the plain stream on a terminal (--interactive): Ctrl-C discards a continued entry", "[repl][terminal]") {
  TempDir home;
  Repl repl(home, {"--interactive"});
  repl.enter("(1 +");  // the terminal echoes it, in canonical mode
  repl.terminal.expect("... ");
  repl.terminal.send("\x03");
  repl.terminal.expect("\r\n> ");
  repl.enter("4");
  repl.terminal.expect("4\r\n> ");
  repl.terminal.send("\x04");
  CHECK(repl.terminal.wait_exit() == 0);
  CHECK(!std::filesystem::exists(home.path() + "/state"));
}

TEST_CASE("SIGTERM inside a long library call ends the session at once, the terminal given back", "[repl][terminal]") {
  // under :exact strict one exact product of rotations by 1° and 7° about integer axes is a
  // single long stretch of Calcium (about 20 s here), where the evaluator polls nothing
  TempDir home;
  Repl repl(home, {"--exact", "strict"});
  repl.enter("rot([1, 2, 3], 1°) * rot([3, 2, 1], 7°)");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(repl.terminal.pid(), SIGTERM);
  // at once: well within the product's 20 s (more under ASan), with a margin for a busy machine
  CHECK(repl.terminal.wait_exit(std::chrono::milliseconds(5000)) == 128 + SIGTERM);
  CHECK(repl.terminal.canonical_mode());
}

TEST_CASE("a one-line banner names the version, :help and :quit, scripts print none", "[repl][terminal]") {
  TempDir home;
  Terminal t(qc::test::quatcalc_path(), {}, home.path());
  t.expect("quatcalc " QUATCALC_VERSION ", exact quaternions. :help for help, :quit or Ctrl-D to leave.\r\n> ");
  CHECK(t.screen().find("quatcalc") == 0);
  auto script = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "1"}, {}, {"NO_COLOR=1"});
  CHECK(script.out == "1\n");
  CHECK(script.err.empty());
  // with --format json every line of standard output is JSON, the banner too
  TempDir json_home;
  Terminal json(qc::test::quatcalc_path(), {"--format", "json"}, json_home.path());
  json.expect("{\"text\": \"quatcalc " QUATCALC_VERSION
              ", exact quaternions. :help for help, :quit or Ctrl-D to leave.\\n\"}\r\n> ");
}

TEST_CASE("help, quit and exit without the ':' get a hint, and the session goes on", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("w = 5");
  repl.terminal.expect("> ");
  for (std::string word : {"help", "quit", "exit"}) {
    repl.enter(word);
    repl.terminal.expect("error: unknown name '" + word + "'; commands start with ':' (:help, :quit)\r\n");
    repl.terminal.expect("> ");
  }
  repl.enter("exit()");
  repl.terminal.expect("error: unknown function 'exit'; commands start with ':' (:help, :quit)\r\n");
  repl.enter("w");
  repl.terminal.expect("5\r\n> ");
  // in a script the hint is an error like any other
  auto script = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "quit"}, {}, {"NO_COLOR=1"});
  CHECK(script.status == 1);
  CHECK(script.err == "-e:1:1: error: unknown name 'quit'; commands start with ':' (:help, :quit)\nquit\n^~~~\n");
}

TEST_CASE("a line ending in a binary operator continues under '... '", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("1 +");
  repl.terminal.expect("... ");
  repl.enter("2 *");
  repl.terminal.expect("... ");
  repl.enter("3");
  repl.terminal.expect("7\r\n> ");
  repl.enter("i ==");
  repl.terminal.expect("... ");
  repl.enter("rot([1, 0, 0], π)");
  repl.terminal.expect("true\r\n> ");
  CHECK(read_text(history_path(home)) == "1 +\\n2 *\\n3\ni ==\\nrot([1, 0, 0], π)\n");
}

TEST_CASE("diagnostics name the entry, and an error in a function names the call", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  repl.enter("f(x, y) = x/y");
  repl.terminal.expect("> ");
  repl.enter("f(1, 2)");
  repl.terminal.expect("1/2\r\n> ");
  repl.enter("f(1, 0)");
  // the error is in entry 1, where the body is; the call in entry 3 is a note
  repl.terminal.expect("[1]:1:13: error: in f(1, 0): division by zero\r\nf(x, y) = x/y\r\n            ^\r\n");
  repl.terminal.expect("[3]:1:1: note: called here\r\nf(1, 0)\r\n^~~~~~~\r\n> ");
}

TEST_CASE("Tab completes the values of :commands and the sequence of euler", "[repl][terminal]") {
  TempDir home;
  Repl repl(home);
  SECTION(":format") {
    repl.terminal.send(":format la\t");
    repl.terminal.expect(":format latex");
    repl.terminal.send("\r");
    repl.terminal.expect("\r\n> ");
    repl.enter("1/2");
    repl.terminal.expect("\\frac{1}{2}\r\n> ");
  }
  SECTION(":mode") {
    repl.terminal.send(":mode ap\t");
    repl.terminal.expect(":mode approx");
    repl.terminal.send("\r");
    repl.terminal.expect("\r\n> ");
    repl.enter("1/4");
    repl.terminal.expect("0.25\r\n> ");
  }
  SECTION("euler's sequence, closed with its quote") {
    repl.terminal.send("euler(rot([0, 0, 1], π/2), \"zx\t\t");
    repl.terminal.expect("zxy");
    repl.terminal.expect("zxz");
    repl.terminal.send("y\t");
    repl.terminal.expect("zxy\"");
    repl.enter(")");
    repl.terminal.expect("(π/2, 0, 0)\r\n> ");
  }
}

TEST_CASE("a help text longer than the screen goes through $PAGER, a short one does not", "[repl][terminal]") {
  TempDir home;
  Repl repl(home, {}, {"PAGER=sed s/^/paged:/"});
  repl.enter(":help functions");
  repl.terminal.expect("paged:Rotations:\r\n");
  repl.terminal.expect("paged:  rot(axis, θ)");
  repl.terminal.expect("> ");
  repl.enter(":help rot");
  repl.terminal.expect("rot(axis, θ) — ");
  repl.terminal.expect("> ");
  CHECK(repl.terminal.screen().find("paged:rot(axis") == std::string::npos);
  repl.enter(":quit");
  CHECK(repl.terminal.wait_exit() == 0);
}

TEST_CASE("a history file that is a FIFO is not used, and the session starts", "[repl][terminal]") {
  // Opening a FIFO for reading waits for a writer: the REPL hung at start-up, deaf to Ctrl-C.
  TempDir home;
  std::filesystem::create_directories(home.path() + "/state/quatcalc");
  REQUIRE(::mkfifo(history_path(home).c_str(), 0600) == 0);
  Repl repl(home);
  CHECK(repl.terminal.screen().find("quatcalc: history not saved: " + history_path(home) +
                                    " is not a regular file\r\n") != std::string::npos);
  repl.enter("1 + 1");
  repl.terminal.expect("2\r\n> ");
  repl.terminal.send("\x04");
  CHECK(repl.terminal.wait_exit() == 0);
  CHECK(std::filesystem::is_fifo(history_path(home)));
}

TEST_CASE("with stdout redirected, prompts and echo stay on the terminal and stdout gets values only",
          "[repl][terminal]") {
  TempDir home;
  const std::string out = home.path() + "/values.json";
  Terminal terminal("/bin/sh", {"-c", "exec \"$0\" --format json >\"$1\"", qc::test::quatcalc_path(), out},
                    home.path());
  terminal.expect("> ");
  terminal.send("1/2");
  terminal.expect("1/2");
  terminal.send("\r");
  terminal.expect("\r\n> ");
  terminal.send("x = (1/0\r");
  terminal.expect("... ");
  terminal.send(")\r");
  terminal.expect("> ");
  terminal.send("\x04");
  CHECK(terminal.wait_exit() == 0);
  CHECK(read_text(out) ==
        "{\"type\": \"scalar\", \"text\": \"1/2\", \"exact\": true, \"value\": 0.5, \"index\": 1}\n"
        "{\"error\": \"division by zero\", \"source\": \"[2]\", \"line\": 1, \"column\": 8}\n");
}
