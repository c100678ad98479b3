// Operation counts: how many real multiplications, additions (and subtractions), divisions, square
// roots and trigonometric calls the algebra's formulas use. Each formula of src/algebra (and the
// language's vector and matrix operators) states its count where it applies the formula, by the
// formula — (a, v)(b, u) is 16 mul + 12 add whatever the values — not by what the number library
// does inside (which skips zeros, and whose comparisons and printing count nothing).
//
// Counting is scoped: a CountScope (the evaluator opens one per statement, cost(expr) one for its
// argument) makes its OpCounts the one the formulas add to, for as long as it lives, on this
// thread only; when it ends the counts are added to the scope it was opened in, unless it was
// opened `isolated` (compare() measures its tasks apart). Outside any scope nothing is counted, so
// no count outlives its statement or passes from one session to another. A PauseCounting stops
// counting for a while: the worked steps recompute intermediate values without adding to the cost.
#pragma once

#include <string>

namespace qc::algebra {

struct OpCounts {
  long mul = 0;
  long add = 0;  // additions and subtractions
  long div = 0;
  long sqrt = 0;
  long trig = 0;  // sin, cos, tan, their inverses and atan2

  OpCounts& operator+=(const OpCounts& o) {
    mul += o.mul;
    add += o.add;
    div += o.div;
    sqrt += o.sqrt;
    trig += o.trig;
    return *this;
  }
  friend OpCounts operator+(OpCounts a, const OpCounts& b) { return a += b; }
  friend OpCounts operator*(long n, OpCounts a) {
    a.mul *= n;
    a.add *= n;
    a.div *= n;
    a.sqrt *= n;
    a.trig *= n;
    return a;
  }
  friend bool operator==(const OpCounts&, const OpCounts&) = default;
  long total() const { return mul + add + div + sqrt + trig; }
};

// "16 mul, 12 add" (the kinds that are not 0; "no operations" when all are).
std::string describe(const OpCounts& c);

namespace detail {
// The counts of the innermost open scope, or null: set only by CountScope and PauseCounting.
OpCounts*& active_counts();
}  // namespace detail

// Adds what one formula costs to the open scope, if any.
inline void count(long mul, long add, long div = 0, long sqrt = 0, long trig = 0) {
  if (OpCounts* c = detail::active_counts()) {
    c->mul += mul;
    c->add += add;
    c->div += div;
    c->sqrt += sqrt;
    c->trig += trig;
  }
}

class CountScope {
 public:
  explicit CountScope(bool isolated = false) : parent_(detail::active_counts()), isolated_(isolated) {
    detail::active_counts() = &counts_;
  }
  ~CountScope() {
    detail::active_counts() = parent_;
    if (parent_ != nullptr && !isolated_) *parent_ += counts_;
  }
  CountScope(const CountScope&) = delete;
  CountScope& operator=(const CountScope&) = delete;
  const OpCounts& counts() const { return counts_; }

 private:
  OpCounts counts_;
  OpCounts* parent_;
  bool isolated_;
};

class PauseCounting {
 public:
  PauseCounting() : saved_(detail::active_counts()) { detail::active_counts() = nullptr; }
  ~PauseCounting() { detail::active_counts() = saved_; }
  PauseCounting(const PauseCounting&) = delete;
  PauseCounting& operator=(const PauseCounting&) = delete;

 private:
  OpCounts* saved_;
};

}  // namespace qc::algebra
