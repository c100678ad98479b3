// The interactive session: reads entries line by line, continues an entry whose bracket is still
// open under a secondary prompt, and runs each complete entry against the one Session, so that
// no error loses a variable. On a terminal, lines come from GNU readline (editing, Tab completion,
// recall of the entries of past sessions); otherwise from a plain stream. Ctrl-C cancels the entry
// being typed, or stops the one being evaluated; Ctrl-D cancels a continued entry, and on an empty
// first line, like :quit, ends the session.
#pragma once

#include <cstddef>
#include <string>

#include "lang/eval/session.hpp"

namespace qc::repl {

struct Options {
  bool line_editing = true;  // GNU readline on a terminal; otherwise a plain stream
  bool history = true;       // read and write the history file
  bool color = false;        // bold prompts (and colored diagnostics if stderr is a terminal)
  std::string history_file;  // empty: default_history_path() (repl/history.hpp)
  std::size_t history_size = 1000;  // entries kept in the file and for recall
  std::string banner;               // a line shown before the first prompt (none if empty)
};

// Returns the exit status: 0 (errors in a session are reported, not fatal), or 2 when stdout
// could not be written (said on stderr; the session ends). A SIGTERM, SIGHUP or SIGQUIT ends the
// process by that signal, after the terminal is restored.
int run(lang::Session& session, const Options& options);

}  // namespace qc::repl
