// Tab completion, apart from readline so that it can be tested as a function: given the line and
// the word being completed, the names that fit, read from the same registries the evaluator uses
// (built-in functions and constants, :commands, the words a :command takes, euler's sequences) and
// from the session (variables, user functions).
//
// Only ASCII names are offered: π and ε are one keystroke's worth of text that no ASCII prefix
// leads to, and their spellings pi and eps are in the list.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/eval/session.hpp"

namespace qc::repl {

struct Completion {
  std::vector<std::string> matches;  // each replaces line[start, end), sorted, without duplicates
  char append = '\0';                // after a sole match: '(' for a function, ' ' for a :command
};

// A \name typed for a character, as Julia's REPL takes it: a Greek letter by its LaTeX name
// (\theta, \alpha, \Omega, \epsilon), the marks of a name (q\bar is q̄, q\check is q̌, v\hat is v̂),
// \inv for ⁻¹, \sup2 and \_1 for a superscript or subscript digit (\supminus ⁻), and the operators quatcalc reads
// (\sqrt √, \times ×, \cdot ·, \langle ⟨, \rangle ⟩, \norm ‖, \deg °, \minus −). `word` is the
// word before the cursor; when it holds a backslash, the completions of what follows it (the name,
// or its character once the name is whole), each keeping the text before the backslash.
std::optional<Completion> complete_backslash(std::string_view word);

// The completions of line[start, end), the word before the cursor as word_break_characters()
// delimits it. After a number ("2p" of 2pi) the number stays and the name after it is completed;
// so do the trailing bytes of a non-ASCII character the word starts with.
Completion complete(const lang::Session& session, std::string_view line, std::size_t start, std::size_t end);

// The bytes at which readline ends the word before the cursor: ASCII punctuation and blanks, and
// the first bytes of non-ASCII characters other than Greek letters and marks (√, ×, °); '\' is a
// word character (\theta, complete_backslash). complete() then finds the name inside, by code
// points, so "rot([0,0,1], √p" completes the "p" and "θ" θ₁.
const std::string& word_break_characters();

// Where the word before line[end] starts, by code points (lang::trailing_word_start), a backslash
// inside it as readline has it: --serve's complete request, which knows the whole line.
std::size_t word_start(std::string_view line, std::size_t end);

}  // namespace qc::repl
