// A named source text and the positions in it. Spans are byte ranges because the lexer works on
// bytes; a Location is what a person reads: a line, and a column that counts code points, so the
// 'x' of "π × x" is at column 5 although it is the seventh byte.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace qc::diag {

// Byte range [begin, end) into Source::text().
struct Span {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool operator==(const Span&) const = default;
};

// 1-based; a tab counts as one column.
struct Location {
  int line;
  int column;
  bool operator==(const Location&) const = default;
};

class Source {
 public:
  // Throws std::length_error for a text a 32-bit Span cannot address.
  Source(std::string name, std::string text);
  // A text that is a piece of a larger one starting at line `first_line` (a row of a data file,
  // a statement read from a pipe as it arrived): its locations count lines from there.
  Source(std::string name, std::string text, int first_line);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  // A byte at or past the end of a line (its "\r\n", or the end of the text) is one column past the
  // line's last character; the end of a text that ends with a newline is on that newline's line.
  // A leading UTF-8 byte order mark is not part of line 1.
  Location locate(std::uint32_t byte) const;
  // Counts code points from the last location asked for when it is on the same line, so that
  // the diagnostics of many statements on one long line cost time linear in the line's length.
  // Without the newline and without a trailing '\r'; empty for a line that does not exist.
  std::string_view line_text(int line) const;
  int line_count() const { return static_cast<int>(line_starts_.size()); }
  int first_line() const { return line_offset_ + 1; }

 private:
  std::string name_;
  std::string text_;
  // Byte offset where each line begins; a final newline does not begin another line.
  std::vector<std::uint32_t> line_starts_;
  int line_offset_ = 0;  // first_line - 1
  std::string_view own_line(int line) const;  // line_text of a line counted from 1 in text_
  // The last location computed by locate(): a byte (at most its line's end), its line and column.
  struct Memo {
    std::uint32_t byte = 0;
    int line = 0;
    int column = 0;
  };
  mutable Memo memo_;
};

// The columns a terminal gives UTF-8 text: its code points, less combining marks (U+0300 to
// U+036F, the ̌ of q̌), which take none. Help tables align by it; a name of width 1 is one letter.
std::size_t display_width(std::string_view text);

// The code point of the valid UTF-8 sequence at `at` and its length in bytes; length 0 if the
// bytes there are no valid sequence. Overlong forms, surrogates and code points past U+10FFFF are
// invalid (RFC 3629, section 4).
struct CodePoint {
  char32_t value;
  std::uint32_t length;
};
CodePoint decode(std::string_view text, std::size_t at);

}  // namespace qc::diag
