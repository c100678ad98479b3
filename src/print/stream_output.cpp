// StreamOutput: each write is flushed at once, so a value shows before a slow next statement
// and a failed write is seen where it happens.
#include "print/stream_output.hpp"

#include <cerrno>
#include <cstring>

#include "print/steps.hpp"
#include "print/value.hpp"

namespace qc::print {

void StreamOutput::write(std::FILE* f, std::string_view s) {
  if (f == out_ && failed_) return;
  errno = 0;
  const bool ok = std::fwrite(s.data(), 1, s.size(), f) == s.size() && std::fflush(f) == 0;
  if (ok || f != out_) return;
  failed_ = true;
  const int error = errno;
  std::clearerr(f);
  std::fprintf(err_, "quatcalc: cannot write to standard output: %s\n",
               error != 0 ? std::strerror(error) : "write error");
  std::fflush(err_);
}

// The steps before the value and the count after it: in JSON inside the value's object
// ({"steps": […], "type": …, "cost": {…}}), otherwise on lines of their own (LaTeX: the steps as
// one aligned block).
void StreamOutput::value(const lang::Value& v) {
  Style style = style_for(session_.settings);
  const lang::StatementTrace& trace = session_.trace;
  if (json()) {
    std::string obj = index_ ? format_json(v, style, session_.index) : format_json(v, style);
    write(out_, with_trace(obj) + "\n");
    return;
  }
  if (session_.settings.format == lang::OutputFormat::csv) {
    // the header once, and again where the columns change (a vector after quaternions)
    CsvRow row = format_csv(v, style);
    std::string line;
    if (row.names != csv_names_) {
      for (const std::string& n : row.names) line += (line.empty() ? "" : ",") + n;
      write(out_, line + "\n");
      csv_names_ = row.names;
      line.clear();
    }
    for (const std::string& c : row.cells) line += (line.empty() ? "" : ",") + c;
    write(out_, line + "\n");
    return;
  }
  write_steps(style);
  write(out_, format_value(v, style) + "\n");
  if (trace.cost) write(out_, format_cost_text(*trace.cost, style.flavour) + "\n");
}

std::string StreamOutput::with_trace(std::string obj) const {
  Style style = style_for(session_.settings);
  const lang::StatementTrace& trace = session_.trace;
  // a statement that drew: its object carries the (last) picture's file and SVG text
  if (!session_.pictures.empty()) {
    const lang::Picture& p = session_.pictures.back();
    obj.pop_back();
    obj += ", \"path\": " + json_string(p.path) + ", \"svg\": " + json_string(p.svg) + "}";
  }
  if (!trace.steps.empty()) obj = "{\"steps\": " + format_steps_json(trace, style) + ", " + obj.substr(1);
  if (trace.cost) {
    obj.pop_back();
    obj += ", \"cost\": " + format_cost_json(*trace.cost) + "}";
  }
  return obj;
}

void StreamOutput::write_steps(const Style& style) {
  const lang::StatementTrace& trace = session_.trace;
  if (trace.steps.empty()) return;
  if (style.flavour == Flavour::latex) write(out_, format_steps_latex(trace, style) + "\n");
  else write(out_, format_steps_text(trace, style));
}

void StreamOutput::assignment_trace(const std::string& name) {
  Style style = style_for(session_.settings);
  const lang::StatementTrace& trace = session_.trace;
  if (json()) {
    std::string obj = "{\"name\": " + json_string(name);
    if (!trace.steps.empty()) obj += ", \"steps\": " + format_steps_json(trace, style);
    if (trace.cost) obj += ", \"cost\": " + format_cost_json(*trace.cost);
    write(out_, obj + "}\n");
    return;
  }
  write_steps(style);
  if (trace.cost) write(out_, format_cost_text(*trace.cost, style.flavour) + "\n");
}

void StreamOutput::named_value(const std::string& name, const lang::Value& v) {
  Style style = style_for(session_.settings);
  if (json()) {
    std::string obj = format_json(v, style);
    write(out_, "{\"name\": " + json_string(name) + ", " + obj.substr(1) + "\n");
    return;
  }
  write(out_, name + " = " + format_value(v, style) + "\n");
}

void StreamOutput::text(std::string_view text) {
  if (json()) {
    write(out_, "{\"text\": " + json_string(text) + "}\n");
    return;
  }
  write(out_, text);
}

void StreamOutput::diagnostic(const diag::Source& source, const diag::Diagnostic& d) {
  if (json()) {
    diag::Location at = source.locate(d.span.begin);
    const char* severity = d.severity == diag::Severity::error     ? "error"
                           : d.severity == diag::Severity::warning ? "warning"
                                                                   : "note";
    write(out_, format_json_diagnostic(severity, d.message, source.name(), at.line, at.column) + "\n");
    return;
  }
  write(err_, diag::render(source, d, color_));
}

}  // namespace qc::print
