// An Output that keeps what a run shows, for evaluator tests: printed values as unicode text in
// the session's style, and diagnostics as "L:C: error: MESSAGE".
#pragma once

#include <string>
#include <vector>

#include "lang/eval/interpreter.hpp"
#include "print/picture.hpp"
#include "print/value.hpp"

namespace qc::test {

struct Capture : lang::Output {
  explicit Capture(lang::Session& s) : session(s) {}
  lang::Session& session;
  std::vector<std::string> values;
  std::vector<std::string> diagnostics;
  std::string texts;

  void value(const lang::Value& v) override {
    values.push_back(print::format_value(v, print::style_for(session.settings)));
  }
  void named_value(const std::string& name, const lang::Value& v) override {
    values.push_back(name + " = " + print::format_value(v, print::style_for(session.settings)));
  }
  void text(std::string_view t) override { texts += t; }
  void diagnostic(const diag::Source& source, const diag::Diagnostic& d) override {
    diag::Location at = source.locate(d.span.begin);
    const char* sev = d.severity == diag::Severity::error     ? "error"
                      : d.severity == diag::Severity::warning ? "warning"
                                                              : "note";
    diagnostics.push_back(std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + sev + ": " + d.message);
  }
};

// Runs `text` in `session` and returns the printed values; diagnostics land in `errors`.
inline std::vector<std::string> eval_in(lang::Session& session, const std::string& text,
                                        std::vector<std::string>* errors = nullptr) {
  Capture c(session);
  lang::run(session, std::make_shared<const diag::Source>("test", text), c);
  if (errors) *errors = c.diagnostics;
  return c.values;
}

// One expression in a fresh session: its printed value, or "error: MESSAGE". The session draws
// (draw's example writes its file into the working directory).
inline std::string eval1(const std::string& text) {
  lang::Session s;
  s.painter = &print::painter();
  std::vector<std::string> errors;
  auto values = eval_in(s, text, &errors);
  if (!errors.empty()) return errors[0].substr(errors[0].find("error: "));
  return values.empty() ? std::string("<nothing>") : values.back();
}

// One statement's printed value on one line (a long tuple or matrix wraps, with an indent, at 80
// columns: the newline and indent become one space), or "error: MESSAGE"; warnings (gimbal lock)
// and notes are not errors. A fresh session that does not draw.
inline std::string eval_line(const std::string& text) {
  lang::Session session;
  std::vector<std::string> diagnostics;
  auto values = eval_in(session, text, &diagnostics);
  for (const std::string& d : diagnostics)
    if (auto at = d.find("error: "); at != std::string::npos) return d.substr(at);
  std::string out, printed = values.empty() ? std::string("<nothing>") : values.back();
  for (std::size_t i = 0; i < printed.size(); ++i) {
    if (printed[i] != '\n') {
      out += printed[i];
      continue;
    }
    out += ' ';
    while (i + 1 < printed.size() && printed[i + 1] == ' ') ++i;
  }
  return out;
}

}  // namespace qc::test
