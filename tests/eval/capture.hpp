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

}  // namespace qc::test
