// Figures for symbolic values (issue 12): in-process ms per product of two fully symbolic dual
// quaternions (16 symbols), per rotation matrix of a symbolic quaternion, per rotation R(q, x) of a
// symbolic point by a unit symbolic quaternion (:assume unit q), each with its printing, and the
// median and the slowest of the runs. Each is to stay under 10 ms. Prints; asserts nothing.
// Run: build/release/bench/bench_symbols
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "algebra/rotation.hpp"
#include "lang/eval/session.hpp"
#include "lang/eval/symbols.hpp"
#include "print/value.hpp"

using namespace qc;

namespace {

// median and maximum, in ms, of `runs` runs of body, each in a fresh session (so no atom or
// symbol is made by an earlier run)
void measure(const char* name, int runs, const std::function<std::string(lang::Session&)>& body) {
  std::vector<double> ms;
  std::string text;
  for (int i = 0; i < runs; ++i) {
    lang::Session session;
    auto t0 = std::chrono::steady_clock::now();
    text = body(session);
    auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%-58s median %7.3f ms   max %7.3f ms   (%d runs, %zu characters printed)\n", name, ms[ms.size() / 2],
              ms.back(), runs, text.size());
}

std::string shown(const lang::Value& v) { return print::format_value(v, print::Style{}); }

}  // namespace

int main() {
  constexpr int runs = 51;
  measure("dual-quaternion product, 16 symbols, and its printing", runs, [](lang::Session& s) {
    auto p = std::get<lang::DualQuaternion>(lang::symbol_value(s, "p", "dual"));
    auto q = std::get<lang::DualQuaternion>(lang::symbol_value(s, "q", "dual"));
    return shown(p * q);
  });
  measure("matrix(q) of a symbolic quaternion, and its printing", runs, [](lang::Session& s) {
    auto q = std::get<lang::Quaternion>(lang::symbol_value(s, "q", "quaternion"));
    algebra::Matrix3 m = algebra::rotation_matrix(q);
    lang::Matrix out(3, 3);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
    return shown(out);
  });
  measure("R(q, [x, y, z]) for a unit symbolic q, and its printing", runs, [](lang::Session& s) {
    lang::Value q = lang::symbol_value(s, "q", "quaternion");
    lang::assume_unit(s, q);
    auto x = std::get<lang::Vector3>(lang::symbol_value(s, "x", "vector"));
    return shown(algebra::rotate(std::get<lang::Quaternion>(q), x));
  });
}
