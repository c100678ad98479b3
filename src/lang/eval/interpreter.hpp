// Runs a program (a script file, an -e string, one REPL entry) statement by statement against a
// Session: parse errors and evaluation errors end their own statement only, and later statements
// still run. What is shown goes to an Output, which the CLI and the REPL implement with the
// printers; the interpreter itself never formats a value.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "diag/diagnostic.hpp"
#include "diag/source.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

class Output {
 public:
  virtual ~Output() = default;
  // The value of an expression statement.
  virtual void value(const Value& v) = 0;
  // One line of :vars.
  virtual void named_value(const std::string& name, const Value& v) = 0;
  // Text a command prints (:help); ends with a newline.
  virtual void text(std::string_view text) = 0;
  virtual void diagnostic(const diag::Source& source, const diag::Diagnostic& d) = 0;
};

struct RunResult {
  int errors = 0;
  bool incomplete = false;  // the input ended inside an open bracket (the REPL reads more)
};

// Runs every statement of `source`. With `stop_if_incomplete`, an input that ends inside an open
// bracket runs nothing and reports incomplete (the REPL's continuation); otherwise it is an error.
RunResult run(Session& session, std::shared_ptr<const diag::Source> source, Output& out,
              bool stop_if_incomplete = false);

}  // namespace qc::lang
