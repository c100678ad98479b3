// Helpers shared by the front-end tests: parse a text and look at the result as dump strings or as
// the one diagnostic of a statement.
#pragma once

#include <string>
#include <variant>

#include "diag/diagnostic.hpp"
#include "lang/dump.hpp"
#include "lang/parser.hpp"

namespace qc::test {

// The dumps of all statements, separated by spaces, as the grammar file's examples write them.
inline std::string dump_all(const lang::ParseResult& result) {
  std::string out;
  for (const lang::Stmt& stmt : result.statements) {
    if (!out.empty()) out += ' ';
    out += lang::dump(stmt);
  }
  return out;
}

inline std::string dump_all(std::string text) {
  const diag::Source source("test", std::move(text));
  return dump_all(lang::parse(source));
}

// The diagnostic of the one statement of `text`, rendered without color; "" if it parsed.
inline std::string first_error(std::string text, std::string name = "t") {
  const diag::Source source(std::move(name), std::move(text));
  const lang::ParseResult result = lang::parse(source);
  for (const lang::Stmt& stmt : result.statements) {
    if (const auto* invalid = std::get_if<lang::Invalid>(&stmt.node)) {
      return diag::render(source, invalid->diagnostic, false);
    }
  }
  return "";
}

}  // namespace qc::test
