// The lexer: UTF-8 source bytes to tokens, in one pass over the input. It rejects what can
// never be valid (NUL bytes, invalid UTF-8, over-long lines, unknown characters) with error tokens
// instead of stopping, so the parser can report the problem for its own statement only.
#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "diag/source.hpp"
#include "lang/token.hpp"

namespace qc::lang {

// Longest line accepted, in bytes, not counting the line end.
inline constexpr std::size_t max_line_bytes = 100000;

// The tokens of a source, lexed as they are asked for, so that a long script is never held as
// one token array: the parser reads ahead as far as it needs and discards what a finished
// statement used. The last token is end_of_input, with an empty span at the end of the text;
// asking past it gives end_of_input again. The Source must outlive the stream.
class TokenStream {
 public:
  explicit TokenStream(const diag::Source& source);
  ~TokenStream();
  TokenStream(const TokenStream&) = delete;
  TokenStream& operator=(const TokenStream&) = delete;

  // Token number i (counting from the start of the text); stays valid until discard_before(j > i).
  const Token& at(std::size_t i);
  void discard_before(std::size_t i);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Every token at once (for tests and tools).
std::vector<Token> lex(const diag::Source& source);

// Where the word that `text` ends with begins, by code points: letters (Greek ones too), digits,
// '_', the marks and subscripts of a name, and ':' (of a :command) are a word's; anything else,
// and a byte that is no UTF-8 character, breaks it. Tab completion's word before the cursor.
std::size_t trailing_word_start(std::string_view text);

}  // namespace qc::lang
