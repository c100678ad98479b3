// Where the REPL's lines come from: GNU readline on a terminal (editing, recall, Tab), or a plain
// stream (the layer `--interactive` tests, as `lua -i` is tested). Both wait for input through
// SignalScope::wait_for_input, so Ctrl-C cancels the line being typed in either.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "lang/eval/session.hpp"
#include "repl/history.hpp"
#include "repl/signals.hpp"

namespace qc::repl {

struct ReadResult {
  enum class Status { line, end, interrupted, terminated };
  Status status = Status::end;
  std::string text;  // the line, without its newline
  int signal = 0;    // for terminated: the signal that ends the session
};

class LineReader {
 public:
  virtual ~LineReader() = default;
  // Shows the prompt ("> ", or "... " for a continuation) and reads one line.
  virtual ReadResult read(bool continuation) = 0;
  // The entry just recorded in the history, for recall (the plain stream has none).
  virtual void remember(const std::string& /*entry*/) {}
  // Whether reading can go on after `end`: readline's end is Ctrl-D on an empty line, a plain
  // stream's is the end of the stream.
  virtual bool resumes_after_end() const { return false; }
};

// Where the readline reader shows prompts and echoes what is typed: stdout on a terminal, else
// stderr, so that values redirected to a file or pipe (a --format json stream) stay values only.
std::FILE* prompt_stream();

// Prompts are bold with color.
std::unique_ptr<LineReader> make_plain_reader(SignalScope& signals, bool color);
// Recall starts with the history's entries; completion reads the session's names.
std::unique_ptr<LineReader> make_readline_reader(SignalScope& signals, const lang::Session& session,
                                                 const History& history, std::size_t history_size, bool color);

}  // namespace qc::repl
