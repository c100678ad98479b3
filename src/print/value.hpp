// Writes a Value as text: vectors (x, y, z); quaternions in the document's pair form
// (a, (x, y, z)) or in sum notation a + x i + y j + z k; dual quaternions (a, v, aε, vε) with a
// zero vector written 0, as the document writes the point (1, 0, 0, x). And the JSON objects of
// --format json. Formats only; never evaluates.
#pragma once

#include <string>
#include <string_view>

#include "lang/eval/session.hpp"
#include "lang/eval/value.hpp"
#include "print/scalar.hpp"

namespace qc::print {

using lang::Notation;

struct Style {
  Flavour flavour = Flavour::unicode;
  Notation notation = Notation::pair;
  int digits = 15;
  bool rationalize = false;
  bool mark_approximate = true;
};

// The printing style a session's settings ask for (json prints its "text" in unicode).
Style style_for(const lang::Settings& settings);

std::string format_value(const lang::Value& value, const Style& style);

// {"type": …, "text": …, "exact": …, "value": …}, no newline.
std::string format_json(const lang::Value& value, const Style& style);
// {"error": …, "source": NAME, "line": L, "column": C}, no newline; `severity` is "error",
// "warning" or "note"; the source is "-e", a FILE, "<stdin>" or a REPL entry "[N]".
std::string format_json_diagnostic(std::string_view severity, std::string_view message, std::string_view source,
                                   int line, int column);
// A JSON string literal, quotes included.
std::string json_string(std::string_view text);

}  // namespace qc::print
