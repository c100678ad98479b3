// Writes a number's Form as text in one of three flavours. One function owns the structure
// (which sub-form needs parentheses, where spaces go) and asks small glyph hooks for √, π, ≈ and
// the operators, which is all that differs between unicode, ascii and LaTeX.
#pragma once

#include <string>

#include "lang/eval/choices.hpp"
#include "number/form.hpp"

namespace qc::print {

// The output format, under the printers' name for the spelling it asks of text; json's text is
// unicode (style_for).
using Flavour = lang::OutputFormat;

struct ScalarStyle {
  Flavour flavour = Flavour::unicode;
  // Mark rounded decimals (≈ in unicode); off in approximate mode, where every value is rounded.
  bool mark_approximate = true;
};

// The top level of a sum is spaced ("2√2 - 1"); sums nested inside a fraction or root are not
// ("(1+√5)/4", "√(2+√2)/2").
std::string format_scalar(const number::Form& form, const ScalarStyle& style);

}  // namespace qc::print
