// The REPL loop over standard input and output (the layer `--interactive` tests, as `lua -i`).
#include "repl/repl.hpp"

#include <cstdio>
#include <iostream>
#include <string>

#include "lang/eval/interpreter.hpp"
#include "print/stream_output.hpp"

namespace qc::repl {

namespace {
constexpr const char* k_prompt = "> ";
constexpr const char* k_continuation = "... ";
}  // namespace

int run(lang::Session& session, const Options& options) {
  print::StreamOutput out(session, stdout, stderr, options.color);
  std::string entry;
  std::string line;
  while (!session.quit_requested) {
    std::fputs(entry.empty() ? k_prompt : k_continuation, stdout);
    std::fflush(stdout);
    if (!std::getline(std::cin, line)) break;
    entry += line;
    entry += '\n';
    auto source = std::make_shared<const diag::Source>("<stdin>", entry);
    lang::RunResult r = lang::run(session, source, out, /*stop_if_incomplete=*/true);
    if (r.incomplete) continue;
    entry.clear();
  }
  if (!session.quit_requested) std::fputs("\n", stdout);
  return 0;
}

}  // namespace qc::repl
