// The interactive session: reads entries line by line, continues an entry whose bracket is still
// open under a secondary prompt, and runs each complete entry against the one Session, so that
// no error loses a variable.
#pragma once

#include "lang/eval/session.hpp"

namespace qc::repl {

struct Options {
  bool line_editing = true;  // line editing on a terminal (this stage reads a plain stream)
  bool history = true;       // read and write the history file
  bool color = false;
};

// Returns the exit status: 0 (errors in a session are reported, not fatal).
int run(lang::Session& session, const Options& options);

}  // namespace qc::repl
