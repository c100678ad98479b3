// The Painter the CLI gives a session (lang/eval/picture.hpp): figures become SVG through
// src/draw, their labels and <desc> written by the value printer in unicode and the session's
// notation; and the :export page, each result in MathML and each picture inline.
#pragma once

#include "lang/eval/picture.hpp"

namespace qc::print {

// The one painter (it holds no state: everything it needs is in the figure and the session).
const lang::Painter& painter();

}  // namespace qc::print
