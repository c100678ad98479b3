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

// The byte offset `count` code points before `at` in `line` (or 0), and after it (or the end).
std::size_t back_code_points(std::string_view line, std::size_t at, int count) {
  while (at > 0 && count > 0) {
    --at;
    if (!is_continuation_byte(line[at])) --count;
  }
  while (at > 0 && is_continuation_byte(line[at])) --at;
  return at;
}

std::size_t forward_code_points(std::string_view line, std::size_t at, int count) {
  while (at < line.size() && count > 0) {
    ++at;
    while (at < line.size() && is_continuation_byte(line[at])) ++at;
    --count;
  }
  return at;
}

// The excerpt as a terminal may be shown it: what is no character, or a control character (a NUL,
// an escape, which would act on the terminal), is U+FFFD, one column as Source::locate counts the
// byte; a stray continuation byte, which locate counts as none, is left out. A tab stays.
void append_shown(std::string& out, std::string_view text) {
  constexpr std::string_view replacement = "\xEF\xBF\xBD";
  for (std::size_t at = 0; at < text.size();) {
    const CodePoint c = decode(text, at);
    if (c.length == 0) {
      if (!is_continuation_byte(text[at])) out += replacement;
      ++at;
      continue;
    }
    const bool control = (c.value < 0x20 && c.value != '\t') || (c.value >= 0x7F && c.value < 0xA0);
    if (control) out += replacement;
    else out.append(text.substr(at, c.length));
    at += c.length;
  }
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
  // Offsets of the span inside the line, clamped to it: a span may start in a byte order mark or
  // run past the end of its line.
  const auto line_begin = static_cast<long long>(line.data() - source.text().data());
  const auto clamp = [&](std::uint32_t byte) {
    return static_cast<std::size_t>(
        std::clamp(static_cast<long long>(byte) - line_begin, 0LL, static_cast<long long>(line.size())));
  };
  const std::size_t caret = clamp(diagnostic.span.begin);
  const std::size_t from = back_code_points(line, caret, excerpt_radius);
  const std::size_t to = forward_code_points(line, caret, excerpt_radius);
  const std::size_t stop = std::clamp(clamp(diagnostic.span.end), caret, to);

  const std::string_view ellipsis = "…";
  if (from > 0) out += ellipsis;
  append_shown(out, line.substr(from, to - from));
  if (to < line.size()) out += ellipsis;
  out += '\n';

  if (from > 0) out += ' ';
  for (const char c : line.substr(from, caret - from)) {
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
