// Tab completion as a function of the line: which names fit the word before the cursor, and what
// follows a sole match.
#include <catch2/catch.hpp>

#include <algorithm>

#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"
#include "lang/eval/interpreter.hpp"
#include "repl/completion.hpp"

using qc::repl::complete;
using qc::repl::Completion;
using Names = std::vector<std::string>;

namespace {

class Discard : public qc::lang::Output {
 public:
  void value(const qc::lang::Value&) override {}
  void named_value(const std::string&, const qc::lang::Value&) override {}
  void text(std::string_view) override {}
  void diagnostic(const qc::diag::Source&, const qc::diag::Diagnostic& d) override {
    if (d.severity == qc::diag::Severity::error) ++errors;  // a lesson may warn (gimbal lock)
  }
  int errors = 0;
};

void run(qc::lang::Session& session, const std::string& text) {
  Discard out;
  qc::lang::run(session, std::make_shared<const qc::diag::Source>("<test>", text), out);
  REQUIRE(out.errors == 0);
}

// The completions of the word that ends the line and starts at `start`.
Completion at_end(const qc::lang::Session& session, const std::string& line, std::size_t start) {
  return complete(session, line, start, line.size());
}

}  // namespace

TEST_CASE("completion: a built-in function gets '(' when it is the only match", "[repl][completion]") {
  qc::lang::Session session;
  Completion c = at_end(session, "un", 0);
  CHECK(c.matches == Names{"unit"});
  CHECK(c.append == '(');
  c = at_end(session, "co", 0);
  CHECK(c.matches == Names{"coeff", "compare", "conj", "cos", "cost"});
  CHECK(c.append == '\0');
  c = at_end(session, "norm", 0);  // norm and norm2: nothing is added yet
  CHECK(c.matches == Names{"norm", "norm2"});
  CHECK(c.append == '\0');
  // a bracket already there is not doubled
  c = complete(session, "un(x)", 0, 2);
  CHECK(c.matches == Names{"unit"});
  CHECK(c.append == '\0');
}

TEST_CASE("completion: constants, variables, user functions and ans", "[repl][completion]") {
  qc::lang::Session session;
  run(session, "width = 3\ndouble(x) = 2x\n");
  // "rot([0,0,1], " ends at a break character, so the word is what follows it
  Completion c = at_end(session, "rot([0,0,1], wi", 13);
  CHECK(c.matches == Names{"width"});
  CHECK(c.append == '\0');
  c = at_end(session, "dou", 0);
  CHECK(c.matches == Names{"double"});
  CHECK(c.append == '(');
  c = at_end(session, "rot([0,0,1], p", 13);
  CHECK(c.matches == Names{"pi", "point", "pose", "pow"});
  c = at_end(session, "e", 0);
  CHECK(c.matches == Names{"eps", "euler", "exp", "expand"});
  CHECK(at_end(session, "ep", 0).matches == Names{"eps"});
  CHECK(at_end(session, "an", 0).matches == Names{"angle"});  // ans has no value yet
  run(session, "1 + 1\n");
  CHECK(at_end(session, "an", 0).matches == Names{"angle", "ans"});
}

TEST_CASE("completion: after a number or √, the name that follows", "[repl][completion]") {
  qc::lang::Session session;
  CHECK(at_end(session, "2p", 0).matches == Names{"2pi", "2point", "2pose", "2pow"});
  CHECK(at_end(session, "1.5de", 0).matches == Names{"1.5deg", "1.5det"});
  CHECK(at_end(session, "1.5deg", 0).matches == Names{"1.5deg"});
  CHECK(at_end(session, "12", 0).matches.empty());
  // readline starts the word after the first byte of √: its other two stay in front
  CHECK(at_end(session, "√deg", 1).matches == Names{"\x88\x9a" "deg"});
  CHECK(at_end(session, "√3deg", 1).matches == Names{"\x88\x9a" "3deg"});
  CHECK(at_end(session, "√de", 3).matches == Names{"deg", "det"});
  CHECK(at_end(session, "2.", 0).matches.empty());
}

TEST_CASE("completion: only ASCII names, and every name when the word is empty", "[repl][completion]") {
  qc::lang::Session session;
  Completion c = at_end(session, "", 0);
  CHECK(c.matches.size() > 30);
  for (const auto& m : c.matches) {
    INFO(m);
    for (unsigned char ch : m) CHECK(ch < 0x80);
  }
  CHECK(std::find(c.matches.begin(), c.matches.end(), "rot") != c.matches.end());
  CHECK(std::find(c.matches.begin(), c.matches.end(), "pi") != c.matches.end());
  CHECK(at_end(session, "zzz", 0).matches.empty());
}

TEST_CASE("completion: :commands after a leading ':', and :help's topics", "[repl][completion]") {
  qc::lang::Session session;
  Completion c = at_end(session, ":he", 0);
  CHECK(c.matches == Names{":help"});
  CHECK(c.append == ' ');
  c = at_end(session, "  :qu", 2);
  CHECK(c.matches == Names{":quit"});
  CHECK(at_end(session, ":", 0).matches.size() >= 9);
  CHECK(at_end(session, "x + :he", 4).matches.empty());  // a command only starts the line
  c = at_end(session, ":help ro", 6);
  CHECK(c.matches == Names{"rot", "rotation", "rotvec"});
  c = at_end(session, ":help rotv", 6);
  CHECK(c.matches == Names{"rotvec"});
  CHECK(c.append == '\0');
  CHECK(at_end(session, ":help fun", 6).matches == Names{"functions"});
  CHECK(at_end(session, ":help mo", 6).matches == Names{"mode"});
  CHECK(at_end(session, ":help rot x", 10).matches.empty());  // :help takes one topic
  CHECK(at_end(session, ":vars x", 6).matches.empty());  // :vars takes no argument
}

TEST_CASE("completion: the values of :mode, :format, :notation and :rationalize", "[repl][completion]") {
  qc::lang::Session session;
  CHECK(at_end(session, ":mode ex", 6).matches == Names{"exact"});
  CHECK(at_end(session, ":mode ", 6).matches == Names{"approx", "exact"});
  CHECK(at_end(session, ":format ", 8).matches == Names{"ascii", "csv", "json", "latex", "unicode"});
  CHECK(at_end(session, ":format la", 8).matches == Names{"latex"});
  CHECK(at_end(session, ":notation s", 10).matches == Names{"sum"});
  CHECK(at_end(session, ":rationalize o", 13).matches == Names{"off", "on"});
  CHECK(at_end(session, ":angles d", 8).matches == Names{"deg"});
  CHECK(at_end(session, ":steps o", 7).matches == Names{"off", "on"});
  CHECK(at_end(session, ":lesson d", 8).matches == Names{"double-cover", "dual-quaternions"});
  CHECK(at_end(session, ":mode exact ", 12).matches.empty());  // one argument only
  CHECK(at_end(session, ":digits 1", 8).matches.empty());
  // every value offered is one the command accepts
  for (const auto& c : qc::lang::commands()) {
    for (std::string_view v : c.values) {
      qc::lang::Session s;
      INFO(":" << c.name << " " << v);
      std::string line(1, ':');
      line.append(c.name).append(1, ' ').append(v);
      if (c.min_args > 1) {  // :assume unit NAME: a name of symbols to take it
        run(s, "sym q : quaternion");
        line.append(" q");
      }
      run(s, line);
    }
  }
}

TEST_CASE("completion: the axis sequence of euler and fromeuler, inside its quotes", "[repl][completion]") {
  qc::lang::Session session;
  std::string line = "euler(q, \"ZY";
  Completion c = at_end(session, line, line.size() - 2);
  CHECK(c.matches == Names{"ZYX", "ZYZ"});
  line = "fromeuler(\"zx";
  c = at_end(session, line, line.size() - 2);
  CHECK(c.matches == Names{"zxy", "zxz"});
  line = "euler(rot([0, 0, 1], 1), \"XYZ";
  c = at_end(session, line, line.size() - 3);
  CHECK(c.matches == Names{"XYZ"});
  CHECK(c.append == '"');
  line = "euler(q, \"";
  CHECK(at_end(session, line, line.size()).matches.size() == 24);
  // a string of another function, or text after the opening quote, gets nothing
  line = "rot(\"ZY";
  CHECK(at_end(session, line, line.size() - 2).matches.empty());
  // each sequence offered is one euler accepts
  for (std::string_view seq : qc::lang::euler_sequences()) {
    qc::lang::Session s;
    INFO(seq);
    std::string call = "euler(rot([1, 2, 3], 1), \"";
    call.append(seq).append("\")");
    run(s, call);
  }
}

TEST_CASE("completion: the word break characters", "[repl][completion]") {
  const std::string& breaks = qc::repl::word_break_characters();
  for (char c : std::string(" \t\n()[],;+-*/^=#"))
    CHECK(breaks.find(c) != std::string::npos);
  for (char c : std::string("az_AZ09:"))
    CHECK(breaks.find(c) == std::string::npos);
  for (std::string_view c : {"√", "×", "°", "·"})  // the first byte of an operator's character
    CHECK(breaks.find(c[0]) != std::string::npos);
  for (char c : std::string("πεθΘq̌"))  // no byte of a Greek letter or a mark of a name
    CHECK(breaks.find(c) == std::string::npos);
}

TEST_CASE("completion: a name that starts with a Greek letter, by code points", "[repl][completion]") {
  qc::lang::Session session;
  run(session, "θ1 = 1; θ2 = 2; width = 3");
  CHECK(at_end(session, "θ", 0).matches == Names{"θ1", "θ2"});
  CHECK(at_end(session, "1 + θ", 4).matches == Names{"θ1", "θ2"});
  CHECK(at_end(session, "2θ", 0).matches == Names{"2θ1", "2θ2"});
  // readline's word may start inside √ or at it: the name's own start is found in it
  CHECK(at_end(session, "√θ", 1).matches == Names{"\x88\x9a" "θ1", "\x88\x9a" "θ2"});
  CHECK(at_end(session, "√θ", 0).matches == Names{"√θ1", "√θ2"});
  CHECK(at_end(session, "×wi", 0).matches == Names{"×width"});
  // --serve's word start, in bytes
  CHECK(qc::repl::word_start("θ", 2) == 0);
  CHECK(qc::repl::word_start("x = √θ₁", 12) == 7);
  CHECK(qc::repl::word_start("√rotation_a", 13) == 3);
  CHECK(qc::repl::word_start(":nota", 5) == 0);
}

TEST_CASE("completion: \\theta and friends become their characters, as in Julia's REPL", "[repl][completion]") {
  qc::lang::Session session;
  // the whole name gives the character; the text before the backslash stays
  CHECK(at_end(session, "\\theta", 0).matches == Names{"θ"});
  CHECK(at_end(session, "x = \\alpha", 4).matches == Names{"α"});
  CHECK(at_end(session, "\\Omega", 0).matches == Names{"Ω"});
  CHECK(at_end(session, "q\\bar", 0).matches == Names{"q\u0304"});
  CHECK(at_end(session, "q\\check", 0).matches == Names{"q\u030C"});
  CHECK(at_end(session, "v\\hat", 0).matches == Names{"v\u0302"});
  CHECK(at_end(session, "q\\inv", 0).matches == Names{"q⁻¹"});
  CHECK(at_end(session, "a\\_1", 0).matches == Names{"a₁"});
  CHECK(at_end(session, "x\\sup2", 0).matches == Names{"x²"});
  CHECK(at_end(session, "\\langle", 0).matches == Names{"⟨"});
  // a prefix gives the names it starts
  CHECK(at_end(session, "\\the", 0).matches == Names{"\\theta"});
  CHECK(at_end(session, "\\ch", 0).matches == Names{"\\check", "\\chi"});
  CHECK(at_end(session, "\\nosuch", 0).matches.empty());
  // the backslash is part of the word readline hands over
  CHECK(qc::repl::word_break_characters().find('\\') == std::string::npos);
}
