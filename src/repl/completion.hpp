// Tab completion, apart from readline so that it can be tested as a function: given the line and
// the word being completed, the names that fit, read from the same registries the evaluator uses
// (built-in functions and constants, :commands, the words a :command takes, euler's sequences) and
// from the session (variables, user functions).
//
// Only ASCII names are offered: π and ε are one keystroke's worth of text that no ASCII prefix
// leads to, and their spellings pi and eps are in the list.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "lang/eval/session.hpp"

namespace qc::repl {

struct Completion {
  std::vector<std::string> matches;  // each replaces line[start, end), sorted, without duplicates
  char append = '\0';                // after a sole match: '(' for a function, ' ' for a :command
};

// The completions of line[start, end), the word before the cursor as word_break_characters()
// delimits it. After a number ("2p" of 2pi) the number stays and the name after it is completed;
// so do the trailing bytes of a non-ASCII character the word starts with.
Completion complete(const lang::Session& session, std::string_view line, std::size_t start, std::size_t end);

// The bytes at which readline ends the word before the cursor: ASCII punctuation and blanks, and
// the first bytes of non-ASCII characters other than Greek letters and marks (√, ×, °); complete()
// then finds the name inside, by code points, so "rot([0,0,1], √p" completes the "p" and "θ" θ₁.
const std::string& word_break_characters();

// Where the word before line[end] starts, by code points (lang::trailing_word_start): --serve's
// complete request, which knows the whole line.
std::size_t word_start(std::string_view line, std::size_t end);

}  // namespace qc::repl
