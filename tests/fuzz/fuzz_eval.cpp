// libFuzzer target over parse + evaluate + print: any input must end in values or diagnostics,
// never a crash, a sanitizer report, a hang or runaway memory. Built two ways: with clang's
// -fsanitize=fuzzer for real fuzzing (scripts/fuzz), and with replay_main.cpp as an ordinary
// test that replays the corpus (examples/ and tests/fuzz/corpus/) in every test run.
#include <cstddef>
#include <cstdint>
#include <string>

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
  }
  void named_value(const std::string&, const qc::lang::Value& v) override { value(v); }
  void text(std::string_view t) override { sink += t.size(); }
  void diagnostic(const qc::diag::Source& source, const qc::diag::Diagnostic& d) override {
    sink += qc::diag::render(source, d, false).size();
  }
  std::size_t sink = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // long inputs add nothing but time
  qc::lang::Session session;
  Discard out(session);
  std::string text(reinterpret_cast<const char*>(data), size);
  qc::lang::run(session, std::make_shared<const qc::diag::Source>("fuzz", std::move(text)), out);
  return 0;
}
