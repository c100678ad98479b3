// Runs a program (a script file, an -e string, one REPL entry) statement by statement against a
// Session: parse errors and evaluation errors end their own statement only, and later statements
// still run. What is shown goes to an Output, which the CLI and the REPL implement with the
// printers; the interpreter itself never formats a value.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.hpp"
#include "diag/source.hpp"
#include "lang/ast.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

class Output {
 public:
  virtual ~Output() = default;
  // The value of an expression statement; the worked steps and counts it has (Session::trace)
  // are shown with it.
  virtual void value(const Value& v) = 0;
  // The steps and counts of an assignment `name = …`, which shows no value (only called when
  // Session::trace has some).
  virtual void assignment_trace(const std::string& name) { (void)name; }
  // One line of :vars.
  virtual void named_value(const std::string& name, const Value& v) = 0;
  // Text a command prints (:help); ends with a newline.
  virtual void text(std::string_view text) = 0;
  virtual void diagnostic(const diag::Source& source, const diag::Diagnostic& d) = 0;
  // The output can no longer be written (stdout closed or full): the run stops.
  virtual bool failed() const { return false; }
};

// Errors shown for one line of a source; the line's later errors are counted (and make the run
// fail) but not shown, after one note saying so. A line of a thousand broken statements would
// otherwise print a thousand diagnostics.
inline constexpr int max_errors_per_line = 10;

// Which of a run's diagnostics are shown, by the rule above (the interpreter's, and --dump-ast's).
class ErrorsPerLine {
 public:
  // `d` itself, the note that the line's other errors are not shown, or nothing.
  std::optional<diag::Diagnostic> shown(const diag::Source& source, const diag::Diagnostic& d);

 private:
  const diag::Source* source_ = nullptr;  // the line of the last diagnostic, and its errors
  int line_ = 0;
  int errors_ = 0;
};

struct RunResult {
  int errors = 0;
};

// Runs every statement of `source`, each as soon as it is parsed.
RunResult run(Session& session, std::shared_ptr<const diag::Source> source, Output& out);

// Runs statements parsed already (the REPL parses an entry first, to see whether its bracket is
// still open); `source` is the text they were parsed from.
RunResult run(Session& session, std::shared_ptr<const diag::Source> source, std::vector<Stmt>& statements,
              Output& out);

// The transcript's comments (session.hpp): those of `source` from where its last recorded
// statement ended up to `upto`, as prose lines; a comment on that statement's own line becomes
// its remark. record_trailing_comments records the rest of the source as an entry of prose alone
// (run does at the end of its source; the REPL, a lesson, after theirs).
std::vector<std::string> take_comments(Session& session, const std::shared_ptr<const diag::Source>& source,
                                       std::size_t upto);
void record_trailing_comments(Session& session, const std::shared_ptr<const diag::Source>& source);

}  // namespace qc::lang
