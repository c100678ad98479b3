// Writes a Value as MathML Core, which Chromium and Firefox typeset natively: for the :export page.
// Scalars come from the same number::Form the text printers use (a fraction is an <mfrac>, a
// root an <msqrt>, π an <mi>); tuples follow the text printer's pair or sum notation and its
// rule that a zero vector slot of a dual quaternion is written 0.
#pragma once

#include <string>
#include <vector>

#include "lang/eval/value.hpp"
#include "print/value.hpp"

namespace qc::print {

// <math display="block">…</math>, the value in `style`'s notation (its flavour is not used).
std::string format_mathml(const lang::Value& value, const Style& style);

// The same formula as inline <math> elements, one a piece, cut where a line may break between
// them (before a + or − of a sum, after a comma of a tuple, but never inside a fraction, a root,
// a script or a table); each piece repeats the rows open at its start. MathML Core has no line
// breaking of its own, so a page sets the pieces side by side and the browser wraps between them.
std::vector<std::string> format_mathml_lines(const lang::Value& value, const Style& style);

}  // namespace qc::print
