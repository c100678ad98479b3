// The open count scope of this thread, and the text of a count.
#include "algebra/op_counts.hpp"

namespace qc::algebra {

namespace detail {
OpCounts*& active_counts() {
  thread_local OpCounts* active = nullptr;
  return active;
}
}  // namespace detail

std::string describe(const OpCounts& c) {
  std::string out;
  auto part = [&](long n, const char* what) {
    if (n != 0) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  part(c.mul, "mul");
  part(c.add, "add");
  part(c.div, "div");
  part(c.sqrt, "sqrt");
  part(c.trig, "trig");
  return out.empty() ? "no operations" : out;
}

}  // namespace qc::algebra
