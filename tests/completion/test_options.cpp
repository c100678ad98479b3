// The option table against what is made from it: every visible row's names and value words are
// in --help and in each shell's completion script, a hidden row in none, a value outside a row's
// choices or range is a usage error (exit 2). The checks loop over the table, so a row added to
// it is checked without a line here.
#include <catch2/catch.hpp>

#include <string>

#include "cli/options.hpp"
#include "subprocess.hpp"

using qc::cli::Completes;
using qc::cli::OptionSpec;

namespace {

qc::test::Completed quatcalc(const std::vector<std::string>& args) {
  return qc::test::run_process(qc::test::quatcalc_path(), args, {}, {"NO_COLOR=1"});
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The line of a bash script's `case $prev in` for an option, and the line after it.
std::string bash_case(const std::string& script, const OptionSpec& o) {
  std::string names;
  for (const std::string& f : o.flags()) names += (names.empty() ? "" : "|") + f;
  std::size_t at = script.find("    " + names + ")\n");
  if (at == std::string::npos) return {};
  std::size_t end = script.find("return ;;", at);
  return script.substr(at, end - at);
}

}  // namespace

TEST_CASE("options: every visible row is in --help with its value words, a hidden row is not", "[options]") {
  auto help = quatcalc({"--help"});
  REQUIRE(help.status == 0);
  for (const OptionSpec& o : qc::cli::option_table()) {
    INFO(o.names);
    if (o.positional()) {
      CHECK(has(help.out, o.names + " " + o.value_text()));
      continue;
    }
    CHECK(has(help.out, o.names) != o.hidden);
    if (!o.hidden) CHECK(has(help.out, o.help));
    if (!o.hidden && !o.choices.empty()) CHECK(has(help.out, o.names + " " + o.value_text()));
  }
}

TEST_CASE("options: each shell's script names every visible option and its choices", "[options][completion]") {
  for (const std::string& shell : qc::cli::completion_shells()) {
    const std::string script = qc::cli::completion_script(shell);
    INFO(shell);
    REQUIRE(!script.empty());
    for (const OptionSpec& o : qc::cli::option_table()) {
      INFO(o.names);
      if (o.positional()) {
        CHECK(has(script, "qc"));  // *.qc files for FILE
        continue;
      }
      for (const std::string& f : o.flags()) {
        // fish names --format as `-l format`, -e as `-s e`
        std::string spelled = shell != "fish" ? f : f.rfind("--", 0) == 0 ? "-l " + f.substr(2) : "-s " + f.substr(1);
        CHECK(has(script, spelled) != o.hidden);
      }
      std::string words;
      for (const std::string& c : o.choices) words += (words.empty() ? "" : " ") + c;
      if (!o.hidden && o.completes == Completes::choices) CHECK(has(script, words));
      if (shell == "bash" && !o.hidden && o.takes_value()) {
        // after the option, bash offers its words, or nothing at all
        std::string branch = bash_case(script, o);
        CHECK(!branch.empty());
        CHECK(has(branch, "compgen -W '" + words + "'") == (o.completes == Completes::choices));
      }
    }
  }
  CHECK(qc::cli::completion_script("tcsh").empty());
}

TEST_CASE("options: a value outside a row's choices or range is a usage error", "[options][cli]") {
  for (const OptionSpec& o : qc::cli::option_table()) {
    if (o.positional() || !o.takes_value()) continue;
    INFO(o.names);
    const std::string flag = o.flags().back();
    if (!o.choices.empty()) {
      auto r = quatcalc({flag, "no-such-word", "-e", "1"});
      CHECK(r.status == 2);
      CHECK(r.out.empty());
    }
    if (o.max > o.min) {
      CHECK(quatcalc({flag, std::to_string(o.max + 1), "-e", "1"}).status == 2);
      CHECK(quatcalc({flag, std::to_string(o.min - 1), "-e", "1"}).status == 2);
    }
  }
}

TEST_CASE("options: --completion prints the script of the shell, the build installs the same",
          "[options][completion]") {
  for (const std::string& shell : qc::cli::completion_shells()) {
    auto r = quatcalc({"--completion", shell});
    CHECK(r.status == 0);
    CHECK(r.out == qc::cli::completion_script(shell));
  }
  CHECK(quatcalc({"--completion", "tcsh"}).status == 2);
}
