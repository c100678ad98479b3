// The command line through the real binary: exit codes, -e and FILE order, stdin mode, JSON,
// diagnostics with caret lines, usage errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "subprocess.hpp"

using qc::test::Completed;

namespace {

Completed quatcalc(const std::vector<std::string>& args, const std::string& input = {}) {
  return qc::test::run_process(qc::test::quatcalc_path(), args, input, {"NO_COLOR=1"});
}

std::string example(const std::string& name) { return qc::test::source_dir() + "/examples/" + name; }

std::string temp_file(const std::string& name, const std::string& text) {
  std::string path = "/tmp/quatcalc-test-" + std::to_string(::getpid()) + "-" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST_CASE("one-shot -e prints values and exits 0", "[cli]") {
  auto r = quatcalc({"-e", "q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])"});
  CHECK(r.status == 0);
  CHECK(r.out == "(1/2, 1/√2, 1/2)\n");
  CHECK(r.err.empty());
}

TEST_CASE("expressions run before files, in one session", "[cli]") {
  std::string f = temp_file("order.qc", "x + 1\n");
  auto r = quatcalc({f, "-e", "x = 41", "-e", "x"});
  CHECK(r.status == 0);
  CHECK(r.out == "41\n42\n");
  std::remove(f.c_str());
}

TEST_CASE("an error reports FILE:LINE:COL, the line and a caret, and later statements run", "[cli]") {
  std::string f = temp_file("err.qc", "1 + 1\n  2 * (3 +\n\t1)/0\nfoo(2)\n3\n");
  auto r = quatcalc({f});
  CHECK(r.status == 1);
  CHECK(r.out == "2\n3\n");
  // inside the bracket opened on line 2 the newline is a space: the statement ends on line 3
  CHECK(r.err == f + ":3:5: error: division by zero\n\t1)/0\n\t   ^\n" + f +
                     ":4:1: error: unknown function 'foo'\nfoo(2)\n^~~\n");
  // a bracket left open says where it was opened; the next statement still runs
  r = quatcalc({"-e", "1; (2 +\n3; 4"});
  CHECK(r.status == 1);
  CHECK(r.out == "1\n4\n");
  CHECK(r.err.find("error: expected ')' to close '(' at 1:4") != std::string::npos);
  std::remove(f.c_str());
}

TEST_CASE("the caret counts code points and copies tabs", "[cli]") {
  auto r = quatcalc({"-e", "\tπ + √2 + foo"});
  CHECK(r.status == 1);
  CHECK(r.err == "-e:1:11: error: unknown name 'foo'\n\tπ + √2 + foo\n\t         ^~~\n");
}

TEST_CASE("stdin that is not a terminal is a script: no prompt, no echo", "[cli]") {
  auto r = quatcalc({}, "x = 2\nx * i\n");
  CHECK(r.status == 0);
  CHECK(r.out == "(0, (2, 0, 0))\n");
  r = quatcalc({"-"}, "1/0\n");
  CHECK(r.status == 1);
  CHECK(r.err.rfind("<stdin>:1:3: error: division by zero\n", 0) == 0);
}

TEST_CASE("exit status 2 for usage errors", "[cli]") {
  CHECK(quatcalc({"--bogus"}).status == 2);
  CHECK(quatcalc({"--format", "xml", "-e", "1"}).status == 2);
  CHECK(quatcalc({"--digits", "0", "-e", "1"}).status == 2);
  CHECK(quatcalc({"--digits", "abc", "-e", "1"}).status == 2);
  CHECK(quatcalc({"-e"}).status == 2);
  auto r = quatcalc({"/nonexistent/file.qc"});
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot read '/nonexistent/file.qc': No such file or directory\n");
  // after --, a name that looks like an option is a file
  r = quatcalc({"--", "--version"});
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot read '--version': No such file or directory\n");
}

TEST_CASE("help and version flags", "[cli]") {
  auto r = quatcalc({"--help"});
  CHECK(r.status == 0);
  CHECK(r.out.find("--format") != std::string::npos);
  CHECK(r.out.find("Exit status: 0 if every statement succeeded") != std::string::npos);
  CHECK(r.out.find("--dump-ast") == std::string::npos);  // hidden
  r = quatcalc({"--version"});
  CHECK(r.status == 0);
  CHECK(r.out.rfind("quatcalc " QUATCALC_VERSION " (Calcium ", 0) == 0);
}

TEST_CASE("JSON: one object per value or error, one per line", "[cli][json]") {
  auto r = quatcalc({"--format", "json", "-e", "1/2; [1, 2, 3]; i; point([3, 1, 0]); cos(1); 1/0"});
  CHECK(r.status == 1);
  CHECK(r.out ==
        "{\"type\": \"scalar\", \"text\": \"1/2\", \"exact\": true, \"value\": 0.5, \"index\": 1}\n"
        "{\"type\": \"vector\", \"text\": \"(1, 2, 3)\", \"exact\": true, \"value\": [1, 2, 3], \"index\": 2}\n"
        "{\"type\": \"quaternion\", \"text\": \"(0, (1, 0, 0))\", \"exact\": true, \"value\": [0, 1, 0, 0], \"index\": "
        "3}\n"
        "{\"type\": \"dualquat\", \"text\": \"(1, 0, 0, (3, 1, 0))\", \"exact\": true, \"value\": [1, 0, 0, 0, 0, 3, "
        "1, 0], \"index\": 4}\n"
        "{\"type\": \"scalar\", \"text\": \"≈0.54030230586814\", \"exact\": false, \"value\": 0.54030230586813977, "
        "\"digits\": \"0.540302305868139717400936\", \"index\": 5}\n"
        "{\"error\": \"division by zero\", \"source\": \"-e\", \"line\": 1, \"column\": 48}\n");
  CHECK(r.err.empty());
  r = quatcalc({"--format", "json", "-e", "cos(π/4)"});
  CHECK(r.out ==
        "{\"type\": \"scalar\", \"text\": \"1/√2\", \"exact\": true, \"value\": 0.70710678118654757, \"index\": 1}\n");
}

TEST_CASE("output options", "[cli]") {
  CHECK(quatcalc({"--notation", "sum", "-e", "rot([0, 0, 1], π/2)"}).out == "1/√2 + 1/√2 k\n");
  CHECK(quatcalc({"--format", "ascii", "-e", "rot([0, 0, 1], π/2)"}).out == "(1/sqrt(2), (0, 0, 1/sqrt(2)))\n");
  CHECK(quatcalc({"--format", "latex", "-e", "cos(π/4)"}).out == "\\frac{1}{\\sqrt{2}}\n");
  CHECK(quatcalc({"--rationalize", "-e", "cos(π/4)"}).out == "√2/2\n");
  CHECK(quatcalc({"--approx", "-e", "cos(π/4)"}).out == "0.707106781186548\n");
  CHECK(quatcalc({"--approx", "--digits", "5", "-e", "1/3"}).out == "0.33333\n");
  // 30 correct digits, not a double's 17
  CHECK(quatcalc({"--digits", "30", "-e", "approx(1/3)"}).out == "≈0.333333333333333333333333333333\n");
}

TEST_CASE("the document's examples run as files", "[cli]") {
  auto r = quatcalc({example("document-example-2.qc")});
  CHECK(r.status == 0);
  CHECK(r.out.find("(1, 0, 0, (3, 3, 4))\n") != std::string::npos);
}

TEST_CASE("the hidden dump-ast flag pins parse trees", "[cli]") {
  auto r = quatcalc({"--dump-ast", "-e", "-1^2; 2i; 4k; x = 1/√2 i"});
  CHECK(r.status == 0);
  CHECK(r.out == "(neg (^ 1 2))\n(* 2 i)\n(* 4 k)\n(= x (* (/ 1 (sqrt 2)) i))\n");
}

TEST_CASE(":quit stops the script with the status so far", "[cli]") {
  auto r = quatcalc({"-e", "1; :quit; 2"});
  CHECK(r.status == 0);
  CHECK(r.out == "1\n");
}

TEST_CASE("hostile input fails cleanly", "[cli][robust]") {
  // NUL byte, invalid UTF-8, a megabyte line, deep nesting: errors, never a crash or a hang
  auto r = quatcalc({}, std::string("1 +\0 2\n", 7));
  CHECK(r.status == 1);
  CHECK(r.err.find("NUL byte") != std::string::npos);
  r = quatcalc({}, "1 + \xC3\x28\n");
  CHECK(r.status == 1);
  CHECK(r.err.find("invalid UTF-8") != std::string::npos);
  r = quatcalc({}, std::string(1 << 20, '1') + "\n");
  CHECK(r.status == 1);
  CHECK(r.err.find("line too long") != std::string::npos);
  r = quatcalc({}, std::string(40000, '(') + "1" + std::string(40000, ')') + "\n");
  CHECK(r.status == 1);
  CHECK(r.err.find("nested too deeply") != std::string::npos);
  r = quatcalc({"-e", "2^(10^9)"});
  CHECK(r.status == 1);
  CHECK(r.err.find("past the limit") != std::string::npos);
  r = quatcalc({"-e", "x = 3^10000; x^100"});
  CHECK(r.status == 1);
  CHECK(r.err.find("too large") != std::string::npos);
}

TEST_CASE("option --angles deg prints the angles of euler, angle, rotvec and screw in degrees, in every format",
          "[cli]") {
  // fromeuler with 30°, 45°, 60° gives back exactly those angles; π/8 is 180/8 = 45/2 degrees
  const std::string program =
      "euler(fromeuler(\"ZYX\", 30°, 45°, 60°), \"ZYX\"); angle(rot([0, 0, 1], π/8)); "
      "rotvec(rot([0, 0, 1], -π/2)); screw(rot([0, 0, 1], π/2) * trans([0, 0, 2])).angle; "
      "angle(rot([0, 0, 1], π/8)) * 2";
  auto r = quatcalc({"--angles", "deg", "-e", program});
  CHECK(r.status == 0);
  CHECK(r.out == "(30°, 45°, 60°)\n(45/2)°\n(0°, 0°, -90°)\n90°\nπ/4\n");
  r = quatcalc(
      {"--angles", "deg", "--format", "ascii", "-e", "angle(rot([0, 0, 1], π/8)); rotvec(rot([1, 0, 0], 90°))"});
  CHECK(r.out == "(45/2)deg\n(90deg, 0deg, 0deg)\n");
  r = quatcalc({"--angles", "deg", "--format", "latex", "-e", "angle(rot([0, 0, 1], π/8))"});
  CHECK(r.out == "\\left(\\frac{45}{2}\\right)^\\circ\n");
  r = quatcalc({"--angles", "deg", "--format", "json", "-e", "angle(rot([0, 0, 1], π/2))"});
  CHECK(r.out ==
        "{\"type\": \"scalar\", \"text\": \"90°\", \"exact\": true, \"value\": 1.5707963267948966, \"index\": 1}\n");
  r = quatcalc({"--angles", "rad", "-e", "angle(rot([0, 0, 1], π/8))"});
  CHECK(r.out == "π/8\n");
  r = quatcalc({"--angles", "grad", "-e", "1"});
  CHECK(r.status == 2);
}

TEST_CASE("LaTeX: record fields and strings are upright text, and a rounded sum is marked once", "[cli]") {
  auto r = quatcalc({"--format", "latex", "-e", "screw(trans([0, 0, 1])); \"Z_Y\""});
  // the colon inside the text: in math it would be spaced as a relation
  CHECK(r.out ==
        "\\left(\\text{axis: }\\left(0, 0, 1\\right), \\text{angle: }0, \\text{displacement: }1, "
        "\\text{moment: }\\left(0, 0, 0\\right)\\right)\n"
        "\\text{Z\\_Y}\n");
  r = quatcalc({"--format", "latex", "--notation", "sum", "-e", "approx(1/4 + k/2); 1/3 + √2 i"});
  CHECK(r.out == "\\approx 0.25 + 0.5 k\n\\frac{1}{3} + \\sqrt{2} i\n");
}

TEST_CASE("LaTeX a class can read: a_ε, full-size fractions in a matrix, a long result in rows", "[cli]") {
  // the dual part's components as the lecture writes them, a_ε: not the product a ε
  auto r = quatcalc({"--format", "latex", "-e", "sym a : dual; dual(a)"});
  CHECK(r.out ==
        "\\left(a_{\\varepsilon,0}, \\left(a_{\\varepsilon,1}, a_{\\varepsilon,2}, "
        "a_{\\varepsilon,3}\\right)\\right)\n");
  // the rotation by π/3 about x: cos π/3 = 1/2, sin π/3 = √3/2
  r = quatcalc({"--format", "latex", "-e", "matrix(rot([1, 0, 0], π/3))"});
  CHECK(r.out == "\\begin{pmatrix}1 & 0 & 0 \\\\[3pt] 0 & \\dfrac{1}{2} & -\\dfrac{\\sqrt{3}}{2} \\\\[3pt] 0 & "
                 "\\dfrac{\\sqrt{3}}{2} & \\dfrac{1}{2}\\end{pmatrix}\n");
  // (a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u): one row a component, brackets that span rows
  // as \bigl( \bigr) (a \left( cannot), the vector's rows indented under its bracket
  r = quatcalc({"--format", "latex", "-e", "sym a b; sym v u : vector; (a, v)*(b, u)"});
  CHECK(r.out == "\\begin{aligned}&\\bigl(a b - v_{1} u_{1} - v_{2} u_{2} - v_{3} u_{3}, \\\\ "
                 "&\\kern0.5em \\bigl(a u_{1} + b v_{1} + v_{2} u_{3} - v_{3} u_{2}, \\\\ "
                 "&\\kern1em a u_{2} + b v_{2} - v_{1} u_{3} + v_{3} u_{1}, \\\\ "
                 "&\\kern1em a u_{3} + b v_{3} + v_{1} u_{2} - v_{2} u_{1}\\bigr)\\bigr)\\end{aligned}\n");
  // a short one stays one line
  CHECK(quatcalc({"--format", "latex", "-e", "(1, [2, 3, 4])"}).out ==
        "\\left(1, \\left(2, 3, 4\\right)\\right)\n");
}

TEST_CASE("an unreadable FILE is named with the system's reason", "[cli]") {
  auto r = quatcalc({"/nonexistent-dir/nonexist.qc"});
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot read '/nonexistent-dir/nonexist.qc': No such file or directory\n");
}

TEST_CASE("JSON diagnostics name their source, a warning comes before the value it concerns", "[cli]") {
  std::string f = temp_file("second.qc", "\n1/0\n");
  auto r = quatcalc({"--format", "json", "-e", "1/0", f});
  CHECK(r.status == 1);
  CHECK(r.out == "{\"error\": \"division by zero\", \"source\": \"-e\", \"line\": 1, \"column\": 3}\n"
                 "{\"error\": \"division by zero\", \"source\": \"" + f + "\", \"line\": 2, \"column\": 3}\n");
  std::remove(f.c_str());
  // euler at gimbal lock warns; the warning is first in JSON and on stderr before the value on stdout
  r = quatcalc({"--format", "json", "-e", "euler(rot([0, 1, 0], π/2), \"ZYX\")"});
  REQUIRE(r.out.find('\n') != std::string::npos);
  CHECK(r.out.substr(0, r.out.find('\n')).starts_with("{\"warning\": \"gimbal lock"));
  CHECK(r.out.find("{\"type\": \"vector\"") > r.out.find("{\"warning\""));
}

TEST_CASE("option --format ascii: :help is ASCII only", "[cli]") {
  auto r = quatcalc({"--format", "ascii", "-e", ":help sqrt"});
  CHECK(r.out == "sqrt(x) - square root of a scalar x >= 0 (also written sqrt(x))\n"
                 "  arguments:  x, a scalar\n"
                 "  definition: sqrt(x)\n"
                 "  example:    sqrt(8)\n"
                 "              2sqrt(2)\n");
}

TEST_CASE("a FILE that is a directory cannot be read: exit 2", "[cli][robust]") {
  auto r = quatcalc({"/"});
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot read '/': Is a directory\n");
  CHECK(r.out.empty());
  // what ran before it has printed
  r = quatcalc({"-e", "1 + 1", "/"});
  CHECK(r.status == 2);
  CHECK(r.out == "2\n");
}

TEST_CASE("strings are checked for NUL bytes and invalid UTF-8 like the rest of the input", "[cli][robust]") {
  auto r = quatcalc({}, std::string("\"a\0b\"\n1\n", 8));
  CHECK(r.status == 1);
  CHECK(r.out == "1\n");
  CHECK(r.err.rfind("<stdin>:1:3: error: NUL byte in input\n", 0) == 0);
  r = quatcalc({"--format", "json"}, "\"\xff\"\n");
  CHECK(r.status == 1);
  CHECK(r.out == "{\"error\": \"invalid UTF-8 byte 0xFF\", \"source\": \"<stdin>\", \"line\": 1, \"column\": 2}\n");
}

TEST_CASE("an unterminated string inside brackets ends its statement at its line", "[cli][robust]") {
  auto r = quatcalc({"-e", "euler(k, \"ZYX)\n1+1\n2+2"});
  CHECK(r.status == 1);
  CHECK(r.out == "2\n4\n");
  CHECK(r.err ==
        "-e:1:10: error: unterminated string: a '\"' is missing before the end of the line\n"
        "euler(k, \"ZYX)\n"
        "         ^~~~~\n");
}

TEST_CASE("a line of many errors gives a short report", "[cli][robust]") {
  // 100 KB of ");" made 7.5 GB of diagnostics: each echoed the whole line and a caret line as long.
  // (What this took is the size of the report, checked below, not a time: the test's timeout
  // stops a run that writes gigabytes.)
  std::string line;
  for (int i = 0; i < 50000; ++i) line += ");";
  auto r = quatcalc({}, line + "\n2\n");
  CHECK(r.status == 1);
  CHECK(r.out == "2\n");
  // 10 errors and a note, each with an excerpt of at most 161 characters and its caret line
  CHECK(r.err.size() < 4000);
  // the caret's character and the 79 after it, and up to 80 before it
  CHECK(r.err.rfind("<stdin>:1:1: error: unexpected ')'\n" + line.substr(0, 80) + "…\n^\n", 0) == 0);
  CHECK(r.err.find("<stdin>:1:21: note: more than 10 errors on this line; the rest are not shown\n" +
                   line.substr(0, 100) + "…\n" + std::string(20, ' ') + "^\n") != std::string::npos);
  CHECK(r.err.find("<stdin>:1:23:") == std::string::npos);
}

TEST_CASE("output that cannot be written is an error: exit 2", "[cli][robust]") {
  const auto shell = [](const std::string& script) {
    return qc::test::run_process("/bin/sh", {"-c", script, qc::test::quatcalc_path()}, {}, {"NO_COLOR=1"});
  };
  auto r = shell("exec \"$0\" -e '1; 2' >/dev/full");
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot write to standard output: No space left on device\n");
  r = shell("exec \"$0\" -e '1/0; 2' >&-");
  CHECK(r.status == 2);
  CHECK(r.err.find("quatcalc: cannot write to standard output: Bad file descriptor\n") != std::string::npos);
  // the interactive loop (here over a plain stream) ends too
  r = qc::test::run_process("/bin/sh", {"-c", "exec \"$0\" --interactive >/dev/full", qc::test::quatcalc_path()},
                            "1\n2\n", {"NO_COLOR=1"});
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot write to standard output: No space left on device\n");
  r = shell("exec \"$0\" --help >/dev/full");
  CHECK(r.status == 2);
  CHECK(r.err == "quatcalc: cannot write to standard output: No space left on device\n");
  // With SIGPIPE ignored, a reader that has gone makes writes fail with EPIPE: quatcalc stops at
  // the first (more than a pipe's 64 KiB of output, so that one surely fails).
  r = shell("trap '' PIPE; { \"$0\" -e 'x = 10^3000; " + std::string(
                "x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x; x") +
            "'; echo \"status $?\" >&2; } | exit 0");
  CHECK(r.err == "quatcalc: cannot write to standard output: Broken pipe\nstatus 2\n");
}

TEST_CASE("option --digits takes a decimal integer only, and 1 or 2 digits read plainly", "[cli]") {
  for (const char* bad : {"0x10", "015x", "15x", "1e1", "+5", " 5", "0", "1001"}) {
    INFO(bad);
    auto r = quatcalc({"--digits", bad, "-e", "1"});
    CHECK(r.status == 2);
    CHECK(r.err.find("takes a decimal integer from 1 to 1000, not '" + std::string(bad) + "'") != std::string::npos);
  }
  // 015 is fifteen (decimal), not thirteen (octal)
  CHECK(quatcalc({"--digits", "015", "-e", "approx(1/3)"}).out == "≈0.333333333333333\n");
  // π ≈ 3.14159, 9.96, 99.6 and 0.0996 to one and two significant digits
  CHECK(quatcalc({"--digits", "1", "-e", "approx(π); approx(9.96); approx(99.6); approx(0.0996)"}).out ==
        "≈3\n≈10\n≈100\n≈0.1\n");
  CHECK(quatcalc({"--digits", "2", "-e", "approx(π); approx(9.96); approx(99.6)"}).out == "≈3.1\n≈10\n≈100\n");
  CHECK(quatcalc({"--approx", "--digits", "1", "-e", "9.96"}).out == "10\n");
}

TEST_CASE("option --dump-ast shows at most 10 errors a line, as a run does", "[cli][robust]") {
  std::string line;
  for (int i = 0; i < 5000; ++i) line += ");";
  auto r = quatcalc({"--dump-ast"}, line + "\n");
  CHECK(r.status == 1);
  CHECK(r.err.size() < 4000);
  CHECK(r.err.find("<stdin>:1:21: note: more than 10 errors on this line; the rest are not shown\n") !=
        std::string::npos);
  CHECK(r.err.find("<stdin>:1:23:") == std::string::npos);
}

TEST_CASE("a NUL, a control character or an invalid byte is not echoed into the diagnostic", "[cli][robust]") {
  auto r = quatcalc({}, std::string("1 +\0 2\n", 7));
  CHECK(r.err == "<stdin>:1:4: error: NUL byte in input\n1 +\xEF\xBF\xBD 2\n   ^\n");
  r = quatcalc({}, "1 + \xC3\x28\n");
  CHECK(r.err.find("\n1 + \xEF\xBF\xBD(\n    ^\n") != std::string::npos);
  r = quatcalc({}, "1 + \x1b[2J 2\n");
  CHECK(r.err.find('\x1b') == std::string::npos);
}
