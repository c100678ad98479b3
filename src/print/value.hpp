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
  // A long tuple of symbolic components one component a line (not in JSON's one-line "text").
  bool wrap = true;
  // Quaternions as (w, x, y, z), the lecture's, or scalar-last (x, y, z, w) in tuples, CSV, JSON.
  lang::Order order = lang::Order::wxyz;
};

// The printing style a session's settings ask for (json prints its "text" in unicode).
Style style_for(const lang::Settings& settings);

std::string format_value(const lang::Value& value, const Style& style);

// {"type": …, "text": …, "exact": …, "value": …}, no newline.
std::string format_json(const lang::Value& value, const Style& style);
// {"type": …, …, "index": N} with the statement's (or row's) number, and, for a ball, "digits":
// the decimal string of every digit it guarantees (an array of them for a tuple).
std::string format_json(const lang::Value& value, const Style& style, long index);

// --format csv: a value's columns, by name (w,x,y,z for a quaternion; a pose, under the order
// xyzw, x,y,z,qx,qy,qz,qw; a matrix m00,m01,… by rows), and its cells, as 17-digit decimals.
struct CsvRow {
  std::vector<std::string> names;
  std::vector<std::string> cells;
};
CsvRow format_csv(const lang::Value& value, const Style& style);

// {"error": …, "source": NAME, "line": L, "column": C}, no newline; `severity` is "error",
// "warning" or "note"; the source is "-e", a FILE, "<stdin>" or a REPL entry "[N]".
std::string format_json_diagnostic(std::string_view severity, std::string_view message, std::string_view source,
                                   int line, int column);
// A JSON string literal, quotes included.
std::string json_string(std::string_view text);

}  // namespace qc::print
