// The REPL loop, the same over readline and over a plain stream: an entry grows line by line while
// the parser reports it incomplete (an open bracket, a trailing operator), is recorded in the
// history once complete, before it runs, and then runs like a script, printing exactly what script
// mode prints (a long text through the pager). Diagnostics name the entry: [3]:1:5 is line 1,
// column 5 of the session's third entry.
#include "repl/repl.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "lang/eval/interpreter.hpp"
#include "lang/parser.hpp"
#include "repl/history.hpp"
#include "repl/line_reader.hpp"
#include "repl/pager.hpp"
#include "repl/signals.hpp"

namespace qc::repl {

namespace {

// Points the session's interrupt at the SIGINT flag for as long as the REPL runs.
class InterruptBinding {
 public:
  InterruptBinding(lang::Session& session, std::atomic<bool>& flag) : session_(session), saved_(session.interrupt) {
    session.interrupt = &flag;
  }
  ~InterruptBinding() { session_.interrupt = saved_; }
  InterruptBinding(const InterruptBinding&) = delete;
  InterruptBinding& operator=(const InterruptBinding&) = delete;

 private:
  lang::Session& session_;
  std::atomic<bool>* saved_;
};

std::optional<HistoryFile> history_file(const Options& options) {
  if (!options.history) return std::nullopt;
  std::optional<std::string> path = options.history_file.empty() ? default_history_path() : options.history_file;
  if (!path) return std::nullopt;
  return HistoryFile(*path, options.history_size);
}

// Runs the session; returns the signal that ends it, or 0. Stops early, with `output_failed`,
// when stdout can no longer be written.
int session_loop(lang::Session& session, const Options& options, SignalScope& signals, bool& output_failed) {
  PagedOutput out(session, stdout, stderr, options.color && isatty(STDERR_FILENO) != 0);
  History history(history_file(options), options.history_size);
  std::unique_ptr<LineReader> reader =
      options.line_editing ? make_readline_reader(signals, session, history, options.history_size, options.color)
                           : make_plain_reader(signals, options.color);
  // as text of the session's format: with --format json a {"text": …} line like :help's
  if (!options.banner.empty()) out.text(options.banner + "\n");
  int entry_number = 1;  // of the entry being read; blank entries are not counted
  // An entry still inside an open bracket runs nothing yet (false): the loop reads another line.
  auto run_entry = [&](const std::string& entry, bool stop_if_incomplete) {
    // (built piece by piece: g++ 12 warns falsely on "literal" + std::string temporaries)
    std::string name(1, '[');
    name.append(std::to_string(entry_number)).append(1, ']');
    auto source = std::make_shared<const diag::Source>(std::move(name), entry);
    lang::ParseResult parsed = lang::parse(*source);
    if (stop_if_incomplete && parsed.incomplete) return false;
    if (history.record(entry) && !history.entries().empty()) reader->remember(history.entries().back());
    SignalScope::Evaluating running;
    if (entry.find_first_not_of(" \t\r\n") != std::string::npos) ++entry_number;
    lang::run(session, source, parsed.statements, out);
    lang::record_trailing_comments(session, source);  // an entry of comments alone is prose on the page
    return true;
  };

  std::string entry;
  while (!session.quit_requested) {
    if (entry.empty()) signals.clear_interrupt();
    ReadResult line = reader->read(!entry.empty());
    switch (line.status) {
      case ReadResult::Status::terminated:
        return line.signal;
      case ReadResult::Status::interrupted:
        entry.clear();
        continue;
      case ReadResult::Status::end:
        if (!entry.empty() && reader->resumes_after_end()) {
          // Ctrl-D under "... " cancels the entry, as Ctrl-C does; on an empty first line it leaves.
          entry.clear();
          std::fputs("\n", stdout);
          std::fflush(stdout);
          continue;
        }
        // At the end of a stream an entry left open is run as it is, so that its error shows.
        if (!entry.empty()) run_entry(entry, false);
        {
          std::FILE* terminal = options.line_editing ? prompt_stream() : stdout;
          std::fputs("\n", terminal);
          std::fflush(terminal);
        }
        return 0;
      case ReadResult::Status::line:
        break;
    }
    entry += line.text;
    entry += '\n';
    if (run_entry(entry, true)) entry.clear();
    if (out.failed()) {
      output_failed = true;
      return 0;
    }
  }
  return 0;
}

}  // namespace

std::FILE* prompt_stream() { return isatty(STDOUT_FILENO) != 0 ? stdout : stderr; }

int run(lang::Session& session, const Options& options) {
  SignalScope signals;
  int ended_by = 0;
  bool output_failed = false;
  {
    InterruptBinding binding(session, signals.interrupt_flag());
    ended_by = session_loop(session, options, signals, output_failed);
  }
  if (ended_by != 0) signals.die_of(ended_by);
  return output_failed ? 2 : 0;
}

}  // namespace qc::repl
