// What the teaching library shares with the evaluator: the record cost(expr) returns.
#pragma once

#include "algebra/op_counts.hpp"
#include "lang/eval/value.hpp"

namespace qc::lang {

// (mul: 16, add: 12, div: 0, sqrt: 0, trig: 0): every kind of operation, in that order.
Record counts_record(const algebra::OpCounts& c, number::Context& ctx);

}  // namespace qc::lang
