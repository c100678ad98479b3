// Keeps grammar/quatcalc.ebnf honest. Its syntax rules must be exactly the "// grammar: rule"
// comments of src/lang/parser.cpp, right-hand sides included, and its lexical and command-line
// rules exactly those of src/lang/lexer.cpp; each such comment must open a function. Every rule
// carries at least one "(* example: INPUT => DUMP *)" line, and each example must parse to its dump.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "syntax_test.hpp"

namespace {

std::vector<std::string> read_lines(const std::string& relative) {
  const std::string path = std::string(QUATCALC_SOURCE_DIR) + "/" + relative;
  std::ifstream file(path);
  INFO("reading " << path);
  REQUIRE(file.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

std::string normalize(const std::string& text) {
  std::istringstream words(text);
  std::string out;
  for (std::string word; words >> word;) out += (out.empty() ? "" : " ") + word;
  return out;
}

struct Example {
  std::string rule;
  std::string input;
  std::string dump;
};

struct Grammar {
  std::map<std::string, std::map<std::string, std::string>> rules;  // section -> name -> rule
  std::vector<Example> examples;
  std::vector<std::string> problems;
};

std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char next = text[++i];
    out += next == 'n' ? '\n' : next == 'r' ? '\r' : next == 't' ? '\t' : next;
  }
  return out;
}

const Grammar& grammar() {
  static const Grammar parsed = [] {
    Grammar g;
    const std::regex section(R"(^\(\* section: ([a-z]+) \*\)$)");
    const std::regex rule(R"(^([a-z_]+) ::= (.*)$)");
    const std::regex example(R"(^\(\* example: (.*) \*\)$)");
    std::string current_section;
    std::string current_rule;
    for (const std::string& line : read_lines("grammar/quatcalc.ebnf")) {
      std::smatch m;
      if (std::regex_match(line, m, section)) {
        current_section = m[1];
      } else if (std::regex_match(line, m, rule)) {
        if (current_section.empty()) g.problems.push_back("rule outside a section: " + line);
        if (!g.rules[current_section].emplace(m[1], normalize(m[2])).second)
          g.problems.push_back("rule twice: " + line);
        current_rule = m[1];
      } else if (line.starts_with("(* example")) {
        const std::string body = std::regex_match(line, m, example) ? std::string(m[1]) : "";
        const std::size_t arrow = body.find(" => ");
        if (arrow == std::string::npos || current_rule.empty()) {
          g.problems.push_back("malformed or misplaced example: " + line);
        } else {
          g.examples.push_back({current_rule, unescape(body.substr(0, arrow)), body.substr(arrow + 4)});
        }
      }
    }
    return g;
  }();
  return parsed;
}

// The "// grammar: name ::= rhs" comments of a source file; each must be the first line of a
// function body, that is, follow a line ending in '{'.
std::map<std::string, std::string> rules_in(const std::string& relative, std::vector<std::string>& problems) {
  const std::regex comment(R"(^\s*// grammar: ([a-z_]+) ::= (.*)$)");
  const std::vector<std::string> lines = read_lines(relative);
  std::map<std::string, std::string> rules;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, comment)) continue;
    if (i == 0 || !lines[i - 1].ends_with('{'))
      problems.push_back(relative + ": does not open a function: " + lines[i]);
    if (!rules.emplace(m[1], normalize(m[2])).second) problems.push_back(relative + ": rule twice: " + lines[i]);
  }
  return rules;
}

std::vector<std::string> names(const std::map<std::string, std::string>& rules) {
  std::vector<std::string> out;
  for (const auto& [name, rhs] : rules) out.push_back(name);
  return out;
}

// As "name ::= rhs" lines, which Catch can print when two sets differ.
std::vector<std::string> lines_of(const std::map<std::string, std::string>& rules) {
  std::vector<std::string> out;
  for (const auto& [name, rhs] : rules) out.push_back(name + " ::= " + rhs);
  return out;
}

}  // namespace

TEST_CASE("grammar: the file reads cleanly", "[grammar]") {
  CHECK(grammar().problems == std::vector<std::string>{});
  CHECK(names(grammar().rules.at("syntax")) ==
        std::vector<std::string>{"argument",   "assignment",   "bracket", "call",            "command", "comparison",
                                 "conjugate",  "expression",   "function_def", "group", "implicit_factor", "inner",
                                 "member",     "norm",         "postfix",   "power",           "prefix",
                                 "primary",    "program",      "separator", "statement",       "sum",
                                 "sym_declaration", "term",       "unary"});
  CHECK(names(grammar().rules.at("lexical")) == std::vector<std::string>{"blank", "comment", "exponent", "identifier",
                                                                         "newline", "number", "operator", "string",
                                                                         "superscript", "token"});
  CHECK(names(grammar().rules.at("commands")) == std::vector<std::string>{"command_line", "word"});
}

TEST_CASE("grammar: the syntax rules are the parser's, word for word", "[grammar]") {
  std::vector<std::string> problems;
  const auto in_parser = rules_in("src/lang/parser.cpp", problems);
  CHECK(problems == std::vector<std::string>{});
  CHECK(lines_of(in_parser) == lines_of(grammar().rules.at("syntax")));
}

TEST_CASE("grammar: the lexical and command-line rules are the lexer's, word for word", "[grammar]") {
  std::vector<std::string> problems;
  const auto in_lexer = rules_in("src/lang/lexer.cpp", problems);
  CHECK(problems == std::vector<std::string>{});
  auto expected = grammar().rules.at("lexical");
  expected.insert(grammar().rules.at("commands").begin(), grammar().rules.at("commands").end());
  CHECK(lines_of(in_lexer) == lines_of(expected));
}

TEST_CASE("grammar: every rule has an example", "[grammar]") {
  std::vector<std::string> without;
  for (const auto& [section, rules] : grammar().rules) {
    for (const auto& [name, rhs] : rules) {
      const bool has = std::any_of(grammar().examples.begin(), grammar().examples.end(),
                                   [&](const Example& e) { return e.rule == name; });
      if (!has) without.push_back(name);
    }
  }
  CHECK(without == std::vector<std::string>{});
}

TEST_CASE("grammar: the examples parse as the file says", "[grammar]") {
  REQUIRE(grammar().examples.size() >= 28);
  for (const Example& example : grammar().examples) {
    INFO("rule " << example.rule << ", example: " << example.input);
    CHECK(qc::test::dump_all(example.input) == example.dump);
  }
}
