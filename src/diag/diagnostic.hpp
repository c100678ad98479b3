// What the front end and the evaluator report, and the one renderer for it, in the form compilers
// use so editors and people can read it: "NAME:L:C: error: MESSAGE", the source line verbatim (an
// excerpt around the caret of a long one), and a caret line under the span.
#pragma once

#include <string>

#include "diag/source.hpp"

namespace qc::diag {

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity;
  Span span;
  std::string message;
};

// A source line is echoed whole up to this many code points either side of the caret; past that
// only those are, with '…' where the line is cut, so a diagnostic on a long line stays short.
inline constexpr int excerpt_radius = 80;

// The caret line copies the tabs before the column from the source line so the caret lines up in
// any tab width; it has '^' under the first character of the span and '~' under the rest of the
// span on that line (within the excerpt). With color, the severity label is bold and colored (red,
// magenta, cyan).
std::string render(const Source& source, const Diagnostic& diagnostic, bool color);

}  // namespace qc::diag
