#include "print/stream_output.hpp"

#include "print/value.hpp"

namespace qc::print {

void StreamOutput::write(std::FILE* f, std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), f);
  std::fflush(f);
}

void StreamOutput::value(const lang::Value& v) {
  Style style = style_for(session_.settings);
  write(out_, (json() ? format_json(v, style) : format_value(v, style)) + "\n");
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
