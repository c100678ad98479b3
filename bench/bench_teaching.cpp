// What teaching costs when it is on, and that it costs nothing when off: the time of a script of
// exact quaternion products and rotations (the PEERS.md kind, 2,000 statements) run through the
// interpreter plain, under :cost on (a count scope a statement, the counts of every formula), and
// under :steps on (the steps recorded, their intermediates computed again; printing not included:
// the Output drops everything). Prints a table; asserts nothing. Run: build/release/bench/bench_teaching
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "lang/eval/interpreter.hpp"

using namespace qc;

namespace {

struct Discard : lang::Output {
  long values = 0, steps = 0;
  lang::Session* session = nullptr;
  void value(const lang::Value&) override {
    ++values;
    steps += static_cast<long>(session->trace.steps.size());
  }
  void named_value(const std::string&, const lang::Value&) override {}
  void text(std::string_view) override {}
  void diagnostic(const diag::Source&, const diag::Diagnostic&) override {}
};

std::string script() {
  std::string s = "q = rot([1, 2, 2], π/3)\np = rot([0, 0, 1], π/4)\n";
  for (int n = 0; n < 1000; ++n) {
    // (built piece by piece: g++ 12 warns falsely on "literal" + std::string temporaries)
    s.append("(").append(std::to_string(n % 7 + 1)).append(", [1/2, ").append(std::to_string(n % 5));
    s.append(", 3/4]) * (1, [2, 3, ").append(std::to_string(n % 3)).append("])\n");
    s.append("R(p, [").append(std::to_string(n % 11)).append(", 1, 2])\n");
  }
  return s;
}

double run(bool steps, bool cost, long& values, long& recorded) {
  lang::Session session;
  session.settings.steps = steps;
  session.settings.cost = cost;
  Discard out;
  out.session = &session;
  auto source = std::make_shared<const diag::Source>("bench", script());
  auto t0 = std::chrono::steady_clock::now();
  lang::run(session, source, out);
  auto t1 = std::chrono::steady_clock::now();
  values = out.values;
  recorded = out.steps;
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

}  // namespace

int main() {
  std::printf("%-44s %10s %8s %8s\n", "2,000 statements (products, rotations)", "ms", "values", "steps");
  for (int round = 0; round < 3; ++round) {
    struct Mode {
      const char* name;
      bool steps, cost;
    } modes[] = {{"plain", false, false}, {":cost on", false, true}, {":steps on", true, false},
                 {":steps on, :cost on", true, true}};
    for (const Mode& m : modes) {
      long values = 0, steps = 0;
      double ms = run(m.steps, m.cost, values, steps);
      std::printf("%-44s %10.1f %8ld %8ld\n", m.name, ms, values, steps);
    }
  }
}
