// The command line: CLI11 options into an Options struct, then -e strings, FILEs, stdin or the
// REPL, in lua.c's order. The only translation unit that includes CLI11.
#pragma once

namespace qc::cli {

// Exit status: 0 when every statement succeeded, 1 when any failed, 2 for a usage error.
int run(int argc, char** argv);

}  // namespace qc::cli
