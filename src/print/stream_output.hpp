// The Output of script and one-shot mode: values to stdout, diagnostics to stderr rendered with
// their caret line, or — with --format json — one JSON object per line on stdout for values and
// errors alike, in the order they happen. Used by the CLI and the REPL alike.
//
// When stdout cannot be written (a full disk, a closed descriptor, a reader that went away with
// SIGPIPE ignored), the first failure is said once on stderr, nothing more is written to stdout,
// and failed() tells the interpreter to stop.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "lang/eval/interpreter.hpp"
#include "print/value.hpp"

namespace qc::print {

class StreamOutput : public lang::Output {
 public:
  StreamOutput(lang::Session& session, std::FILE* out, std::FILE* err, bool color)
      : session_(session), out_(out), err_(err), color_(color) {}

  void value(const lang::Value& v) override;
  void assignment_trace(const std::string& name) override;
  void named_value(const std::string& name, const lang::Value& v) override;
  void text(std::string_view text) override;
  void diagnostic(const diag::Source& source, const diag::Diagnostic& d) override;
  bool failed() const override { return failed_; }
  // JSON values carry "index", the statement's (or row's) number; --serve's replies, which carry
  // their request's id, do not.
  void set_index(bool on) { index_ = on; }

 protected:
  const lang::Session& session() const { return session_; }

 private:
  bool json() const { return session_.settings.format == lang::OutputFormat::json; }
  void write(std::FILE* f, std::string_view s);
  // a JSON object with the session's trace ("steps" first, "cost" last)
  std::string with_trace(std::string obj) const;
  void write_steps(const Style& style);

  lang::Session& session_;
  std::FILE* out_;
  std::FILE* err_;
  bool color_;
  bool failed_ = false;
  bool index_ = true;
  std::vector<std::string> csv_names_;  // the columns of the last CSV header written
};

}  // namespace qc::print
