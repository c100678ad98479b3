// A program run on a real pseudo-terminal (forkpty), for the REPL tests: the test types keys and
// waits, with a timeout, for text to appear on the screen. Nothing sleeps a fixed time: every wait
// is for an event (some output, a terminal mode, the process's end).
//
// Each Terminal gets a fresh temporary home (HOME and XDG_STATE_HOME point into it, so the history
// file is the test's own), INPUTRC=/dev/null, TERM=dumb (readline then draws with plain text and
// "\r"), NO_COLOR=1 and a UTF-8 locale; `env` entries "NAME=value" replace those, and "NAME" alone
// removes a variable.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "temp_dir.hpp"

namespace qc::test {

class Terminal {
 public:
  static constexpr std::chrono::milliseconds default_timeout{15000};

  // Starts `program args…` with its home in `home` (which outlives this Terminal).
  Terminal(const std::string& program, const std::vector<std::string>& args, const std::string& home,
           const std::vector<std::string>& env = {});
  ~Terminal();  // kills the program if it is still running
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  // Types `keys` (a raw byte string: "\r" is Enter, "\t" Tab, "\x03" Ctrl-C, "\x04" Ctrl-D,
  // "\x1b[A" Up).
  void send(std::string_view keys);

  // Waits until `text` appears on the screen after the end of the last match, and moves past it.
  // Throws, with everything shown so far, if it does not appear within the timeout.
  void expect(std::string_view text, std::chrono::milliseconds timeout = default_timeout);

  // Waits until the terminal is back in canonical mode (ICANON): readline has handed over a line,
  // and the entry is being evaluated. Throws on timeout.
  void expect_canonical_mode(std::chrono::milliseconds timeout = default_timeout);

  // The CPU time the program has used so far, in clock ticks (utime + stime of /proc/PID/stat),
  // or -1 if it cannot be read.
  long cpu_ticks() const;

  // Waits until the program has used `ticks` clock ticks of CPU more than `since`: it is then in
  // the middle of a computation, however fast the machine, and not merely between two steps (a
  // step takes far less than a tick) or waiting for the scheduler. Throws on timeout.
  void expect_cpu(long since, long ticks, std::chrono::milliseconds timeout = default_timeout);

  // Waits for the program to end (reading all it writes); returns its exit status, or 128 + the
  // signal number that ended it. Throws on timeout.
  int wait_exit(std::chrono::milliseconds timeout = default_timeout);

  // Everything shown since the start, and since the end of the last match.
  const std::string& screen() const { return screen_; }
  std::string_view unmatched() const { return std::string_view(screen_).substr(matched_); }

  // Whether the terminal is in canonical mode with echo (as a shell leaves it).
  bool canonical_mode() const;

  pid_t pid() const { return pid_; }

 private:
  // Reads what is available, waiting up to `wait`; false at end of output.
  bool pump(std::chrono::milliseconds wait);
  [[noreturn]] void fail(const std::string& what) const;

  int master_ = -1;
  pid_t pid_ = -1;
  std::optional<int> status_;
  bool output_open_ = true;
  std::string screen_;
  std::size_t matched_ = 0;
};

// The screen text with control characters made visible, for failure messages.
std::string visible(std::string_view text);

}  // namespace qc::test
