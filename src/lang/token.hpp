// The tokens the lexer hands to the parser. A token is a kind and a span; its text is a view of the
// source bytes, so a number literal reaches the parser (and the AST) exactly as it was written.
#pragma once

#include <string>
#include <string_view>

#include "diag/source.hpp"

namespace qc::lang {

enum class TokenKind {
  number,
  string,  // "ZYX": a function's option
  identifier,
  word,  // one whitespace-separated argument of a :command
  plus,
  minus,
  star,
  middle_dot,
  slash,
  cross,
  caret,
  degree,
  sqrt,
  cube_root,    // ∛, as the printer writes ∛2
  fourth_root,  // ∜
  equals,
  equal_equal,  // ==
  not_equal,    // !=
  tilde_equal,  // ~=, the same rotation
  period,       // . of a component, v.x
  comma,
  semicolon,
  colon,
  left_paren,
  right_paren,
  left_bracket,
  right_bracket,
  left_angle,   // ⟨ of ⟨x, y⟩, the inner product
  right_angle,  // ⟩
  double_bar,   // ‖ (or |) on either side of ‖x‖, the norm
  bar,          // postfix conjugation: the combining macron of q̄, or ' (q')
  superscript,  // ², ⁻¹: a power as the lecture writes it
  newline,
  end_of_input,
  error,  // input the lexer rejects; the parser turns it into the statement's diagnostic
};

struct Token {
  TokenKind kind;
  diag::Span span;
  std::string_view text;  // the bytes of span; a view into the Source, which must outlive the token
  std::string message;    // error tokens only, e.g. "NUL byte in input"
  // Error tokens only: the statement ends at the line end after this token even inside brackets
  // (an unterminated string, whose closing bracket is lost inside it).
  bool ends_statement = false;
};

}  // namespace qc::lang
