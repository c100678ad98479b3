// The plain stream: a prompt on stdout, then bytes from standard input up to a newline. It reads
// the descriptor itself, not std::cin, so that a wait can be woken by Ctrl-C.
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "repl/line_reader.hpp"

namespace qc::repl {

namespace {

class PlainReader : public LineReader {
 public:
  PlainReader(SignalScope& signals, bool color) : signals_(signals), color_(color) {}

  ReadResult read(bool continuation) override {
    const char* prompt = continuation ? "... " : "> ";
    if (color_) {
      std::fprintf(stdout, "\033[1m%s\033[0m", prompt);
    } else {
      std::fputs(prompt, stdout);
    }
    std::fflush(stdout);
    for (;;) {
      if (std::size_t newline = buffer_.find('\n'); newline != std::string::npos) {
        ReadResult r{ReadResult::Status::line, buffer_.substr(0, newline), 0};
        buffer_.erase(0, newline + 1);
        return r;
      }
      if (at_end_) {
        if (buffer_.empty()) return {};
        ReadResult r{ReadResult::Status::line, std::move(buffer_), 0};  // a last line without '\n'
        buffer_.clear();
        return r;
      }
      Wake wake = signals_.wait_for_input(STDIN_FILENO);
      if (wake.terminate != 0) return {ReadResult::Status::terminated, {}, wake.terminate};
      if (wake.interrupted) {
        buffer_.clear();  // the part of a line typed so far goes with the entry
        std::fputs("\n", stdout);
        std::fflush(stdout);
        return {ReadResult::Status::interrupted, {}, 0};
      }
      if (!wake.readable) continue;
      char chunk[4096];
      ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) {
        at_end_ = true;
      } else {
        buffer_.append(chunk, static_cast<std::size_t>(n));
      }
    }
  }

 private:
  SignalScope& signals_;
  bool color_;
  std::string buffer_;
  bool at_end_ = false;
};

}  // namespace

std::unique_ptr<LineReader> make_plain_reader(SignalScope& signals, bool color) {
  return std::make_unique<PlainReader>(signals, color);
}

}  // namespace qc::repl
