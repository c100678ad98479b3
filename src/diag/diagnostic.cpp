// Renders a Diagnostic against its Source. The caret line is built from the same code-point count
// as Source::locate, so the caret sits under the column the header line reports.
#include "diag/diagnostic.hpp"

#include <algorithm>
#include <string_view>

namespace qc::diag {
namespace {

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

std::string_view label(Severity severity) {
  switch (severity) {
    case Severity::error: return "error:";
    case Severity::warning: return "warning:";
    case Severity::note: return "note:";
  }
  return "error:";
}

std::string_view color_of(Severity severity) {
  switch (severity) {
    case Severity::error: return "\033[1;31m";
    case Severity::warning: return "\033[1;35m";
    case Severity::note: return "\033[1;36m";
  }
  return "\033[1;31m";
}

}  // namespace

std::string render(const Source& source, const Diagnostic& diagnostic, bool color) {
  const Location at = source.locate(diagnostic.span.begin);
  const std::string_view line = source.line_text(at.line);

  std::string out = source.name() + ':' + std::to_string(at.line) + ':' + std::to_string(at.column) + ": ";
  if (color) out += color_of(diagnostic.severity);
  out += label(diagnostic.severity);
  if (color) out += "\033[0m";
  out += ' ';
  out += diagnostic.message;
  out += '\n';
  out += line;
  out += '\n';

  // Offsets of the span inside the line, clamped to it: a span may start in a byte order mark or
  // run past the end of its line.
  const auto line_begin = static_cast<long long>(line.data() - source.text().data());
  const auto clamp = [&](std::uint32_t byte) {
    return static_cast<std::size_t>(
        std::clamp(static_cast<long long>(byte) - line_begin, 0LL, static_cast<long long>(line.size())));
  };
  const std::size_t caret = clamp(diagnostic.span.begin);
  const std::size_t stop = std::max(caret, clamp(diagnostic.span.end));

  for (const char c : line.substr(0, caret)) {
    if (!is_continuation_byte(c)) out += c == '\t' ? '\t' : ' ';
  }
  out += '^';
  const auto covered = std::count_if(line.begin() + caret, line.begin() + stop,
                                     [](char c) { return !is_continuation_byte(c); });
  if (covered > 1) out.append(static_cast<std::size_t>(covered - 1), '~');
  out += '\n';
  return out;
}

}  // namespace qc::diag
