// GNU readline through its alternate (callback) interface: this loop waits for input itself, so
// that a signal can wake it, and feeds readline one character at a time. Readline's own signal
// handling is off (rl_catch_signals = 0); signals.hpp handles them, and on Ctrl-C this reader
// cancels the line the way readline's handler would (free the line state, clean up any partial
// key sequence or search, restore the terminal) and starts afresh.
//
// Readline is a set of globals, so the line handler and the completion function reach this reader
// through `active`; there is only ever one.
#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "repl/completion.hpp"
#include "repl/line_reader.hpp"

namespace qc::repl {

namespace {

class ReadlineReader;
ReadlineReader* active = nullptr;

class ReadlineReader : public LineReader {
 public:
  ReadlineReader(SignalScope& signals, const lang::Session& session, const History& history, std::size_t history_size,
                 bool color)
      : signals_(signals), session_(session) {
    // Readline's markers \001 … \002 enclose what takes no room on the screen.
    prompt_ = color ? "\001\033[1m\002> \001\033[0m\002" : "> ";
    continuation_prompt_ = color ? "\001\033[1m\002... \001\033[0m\002" : "... ";
    active = this;
    rl_readline_name = "quatcalc";  // for $if quatcalc in ~/.inputrc
    rl_outstream = prompt_stream();
    rl_catch_signals = 0;
    rl_catch_sigwinch = 0;
    rl_initialize();  // reads ~/.inputrc; what follows overrides it
    // Readline 8.1+ would wrap every line in bracketed-paste escapes.
    rl_variable_bind("enable-bracketed-paste", "off");
    if (MB_CUR_MAX == 1) {
      // In a single-byte locale readline would turn √ or π into Meta keys; pass the bytes through.
      rl_variable_bind("input-meta", "on");
      rl_variable_bind("output-meta", "on");
      rl_variable_bind("convert-meta", "off");
    }
    rl_basic_word_break_characters = word_break_characters().c_str();
    rl_completer_word_break_characters = word_break_characters().c_str();
    rl_attempted_completion_function = attempt_completion;
    using_history();
    stifle_history(static_cast<int>(std::min<std::size_t>(history_size, INT_MAX)));
    for (const auto& entry : history.entries()) add_history(entry.c_str());
  }

  ~ReadlineReader() override {
    if (installed_) rl_callback_handler_remove();
    rl_attempted_completion_function = nullptr;
    rl_clear_history();
    active = nullptr;
  }

  ReadResult read(bool continuation) override {
    done_ = false;
    rl_callback_handler_install(continuation ? continuation_prompt_.c_str() : prompt_.c_str(), on_line);
    installed_ = true;
    for (;;) {
      Wake wake = signals_.wait_for_input(STDIN_FILENO);
      if (wake.resized) rl_resize_terminal();
      if (wake.terminate != 0) {
        cancel_line(false);
        return {ReadResult::Status::terminated, {}, wake.terminate};
      }
      if (wake.interrupted) {
        cancel_line(true);
        return {ReadResult::Status::interrupted, {}, 0};
      }
      if (!wake.readable) continue;
      rl_callback_read_char();
      if (done_) return std::move(result_);
    }
  }

  void remember(const std::string& entry) override { add_history(entry.c_str()); }
  bool resumes_after_end() const override { return true; }

 private:
  // The line handler: readline has a whole line (or end of input).
  static void on_line(char* line) {
    ReadlineReader& self = *active;
    if (line == nullptr) {
      self.result_ = {ReadResult::Status::end, {}, 0};
    } else {
      self.result_ = {ReadResult::Status::line, line, 0};
      std::free(line);
    }
    // Removing the handler here keeps readline from showing a new prompt before the entry runs,
    // and gives the terminal back its normal mode while it runs (so Ctrl-C is a signal).
    rl_callback_handler_remove();
    self.installed_ = false;
    self.done_ = true;
  }

  // The line typed so far stays on the screen, followed by ^C (if the terminal echoes control
  // characters) on Ctrl-C, and is forgotten; the terminal gets its normal mode back.
  void cancel_line(bool echo_interrupt) {
    rl_point = rl_end;
    rl_redisplay();
    rl_free_line_state();
    rl_callback_sigcleanup();
    if (echo_interrupt) rl_echo_signal_char(SIGINT);
    rl_cleanup_after_signal();
    std::fputs("\n", rl_outstream);
    std::fflush(rl_outstream);
    rl_callback_handler_remove();
    installed_ = false;
  }

  // Readline's generator protocol: state 0 starts over; each call returns a copy it frees.
  static char* next_match(const char*, int state) {
    ReadlineReader& self = *active;
    if (state == 0) self.next_match_ = 0;
    if (self.next_match_ >= self.matches_.size()) return nullptr;
    return strdup(self.matches_[self.next_match_++].c_str());
  }

  static char** attempt_completion(const char* text, int start, int end) {
    rl_attempted_completion_over = 1;  // no file names, even when nothing matches
    Completion c = complete(active->session_, rl_line_buffer, static_cast<std::size_t>(start),
                            static_cast<std::size_t>(end));
    if (c.matches.empty()) return nullptr;
    active->matches_ = std::move(c.matches);
    rl_completion_append_character = c.append;
    return rl_completion_matches(text, next_match);
  }

  SignalScope& signals_;
  const lang::Session& session_;
  std::string prompt_;
  std::string continuation_prompt_;
  std::vector<std::string> matches_;
  std::size_t next_match_ = 0;
  ReadResult result_;
  bool done_ = false;
  bool installed_ = false;
};

}  // namespace

std::unique_ptr<LineReader> make_readline_reader(SignalScope& signals, const lang::Session& session,
                                                 const History& history, std::size_t history_size, bool color) {
  return std::make_unique<ReadlineReader>(signals, session, history, history_size, color);
}

}  // namespace qc::repl
