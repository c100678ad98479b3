// What a statement shows besides its value when teaching: its worked steps and its operation
// counts. The evaluator records them on the Session (Session::trace) as the statement runs; the
// printers read them from there, before (steps) and after (cost) the value, and so can any later
// caller (an exported page, a kernel) until the next statement starts.
//
// A step's formula is text in the document's notation, in Unicode, with two kinds of marked
// spans the printers treat apart: \x01name\x02 a user's name (a variable or function: upright,
// escaped, in LaTeX) and \x03words\x04 plain words (\text{…} in LaTeX). Everything else is
// formula: letters, ⟨ ⟩ ‖ √ ⁻¹ ² ̂ ̄ ̌ ε θ π and the like.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/op_counts.hpp"
#include "lang/eval/value.hpp"

namespace qc::lang {

struct Step {
  int depth = 0;                // 0 for the statement, 1 inside a user function it calls, …
  std::string formula;          // "(a, v)(b, u) = (ab − ⟨v, u⟩, a u + b v + v × u)"
  std::optional<Value> value;   // what it comes to; none for a heading (a user function's call)
};

// Marks a user's name, or plain words, inside a formula.
inline std::string formula_name(const std::string& name) { return "\x01" + name + "\x02"; }
inline std::string formula_words(const std::string& words) { return "\x03" + words + "\x04"; }

struct StatementTrace {
  // A statement keeps at most this many steps (a recursion of user functions could make millions);
  // the rest are counted in `omitted` and said in one line.
  // And at most this many bytes of formulas (a step of a huge value is long), the first steps
  // kept as for the count: a derivation read from its start.
  static constexpr std::size_t k_max_steps = 500;
  static constexpr std::size_t k_max_step_bytes = std::size_t{1} << 20;

  std::vector<Step> steps;
  std::size_t omitted = 0;
  std::size_t bytes = 0;  // of the kept steps' formulas
  std::optional<algebra::OpCounts> cost;  // set under :cost on

  void add(Step step) {
    if (steps.size() < k_max_steps && bytes + step.formula.size() <= k_max_step_bytes) {
      bytes += step.formula.size();
      steps.push_back(std::move(step));
    } else {
      ++omitted;
    }
  }
  bool empty() const { return steps.empty() && !cost; }
};

}  // namespace qc::lang
