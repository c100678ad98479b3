// libFuzzer target over parse + evaluate + print: any input must end in values or diagnostics,
// never a crash, a sanitizer report, a hang or runaway memory. Built two ways: with clang's
// -fsanitize=fuzzer for real fuzzing (scripts/fuzz), and with replay_main.cpp as an ordinary
// test that replays the corpus (examples/ and tests/fuzz/corpus/) in every test run.
//
// The last byte of an input also picks a harness for what the interpreter meets from outside: an
// output that fails after some writes (stdout full or closed), or a Ctrl-C that arrives after
// some output. Most inputs end in a newline, which picks neither. An input that starts with '{'
// is --serve's: one JSON request a line (the Jupyter kernel's code, complete and inspect).
//
// An "internal error" diagnostic (a bug of quatcalc caught at its statement) is a finding too:
// the target aborts on one, so the fuzzer keeps the input and the corpus replay fails.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cli/serve.hpp"
#include "lang/eval/interpreter.hpp"
#include "print/value.hpp"

namespace {

// Formats everything, as a real run would, and throws it away.
struct Discard : qc::lang::Output {
  explicit Discard(qc::lang::Session& s) : session(s) {}
  qc::lang::Session& session;
  void value(const qc::lang::Value& v) override {
    auto style = qc::print::style_for(session.settings);
    sink += qc::print::format_value(v, style).size() + qc::print::format_json(v, style).size();
    wrote();
  }
  void named_value(const std::string&, const qc::lang::Value& v) override { value(v); }
  void text(std::string_view t) override {
    sink += t.size();
    wrote();
  }
  void diagnostic(const qc::diag::Source& source, const qc::diag::Diagnostic& d) override {
    std::string shown = qc::diag::render(source, d, false);
    internal_error_found(shown);
    sink += shown.size();
    wrote();
  }

  static void internal_error_found(const std::string& text) {
    if (text.find("internal error") == std::string::npos) return;
    std::fprintf(stderr, "fuzz: an internal error:\n%s\n", text.c_str());
    std::abort();
  }
  bool failed() const override { return writes_left == 0; }

  void wrote() {
    if (writes_left > 0) --writes_left;
    if (interrupt_after > 0 && --interrupt_after == 0) interrupt.store(true);
  }

  std::size_t sink = 0;
  int writes_left = -1;  // the output fails once this reaches 0; -1: never
  int interrupt_after = 0;  // Ctrl-C after this many writes; 0: never
  std::atomic<bool> interrupt{false};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // long inputs add nothing but time
  qc::lang::Session session;
  // 10^7 steps take seconds in a sanitizer build, past libFuzzer's timeout; the limit itself is
  // what matters here, not its size.
  session.limits.max_steps = 100'000;
  Discard out(session);
  const unsigned last = size > 0 ? data[size - 1] : 0;
  if (last % 8 == 4 || last % 8 == 5) out.writes_left = 1 + static_cast<int>(last / 8 % 4);
  if (last % 8 == 6 || last % 8 == 7) {
    out.interrupt_after = 1 + static_cast<int>(last / 8 % 4);
    session.interrupt = &out.interrupt;
  }
  std::string text(reinterpret_cast<const char*>(data), size);
  if (!text.empty() && text[0] == '{') {
    char* buffer = nullptr;
    std::size_t length = 0;
    std::FILE* replies = open_memstream(&buffer, &length);
    if (replies == nullptr) return 0;
    qc::cli::serve_text(session, text, replies);
    std::fclose(replies);
    std::string answered(buffer, length);
    std::free(buffer);
    Discard::internal_error_found(answered);
    return 0;
  }
  qc::lang::run(session, std::make_shared<const qc::diag::Source>("fuzz", std::move(text)), out);
  return 0;
}
