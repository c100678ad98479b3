// The worked steps of the document's operations: given an operation, its operands and its result,
// the records {formula, value} a teacher writes on the board — the formula with symbols, the
// operands' values, each intermediate value on its own line, the result. The evaluator calls these
// after it has computed a result (only while the session records steps); the intermediates are
// computed again here with counting paused, so steps never change a statement's cost.
#pragma once

#include <span>

#include "lang/ast.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

struct Builtin;

// a op b = result, for the operators of the algebra (comparisons show nothing).
void record_binary(Session& session, int depth, BinaryOp op, const Value& a, const Value& b, const Value& result);
// name(args) = result, for a built-in; the scalar functions (sin, √, …) show nothing.
void record_call(Session& session, int depth, const Builtin& builtin, std::span<const Value> args, const Value& result);

}  // namespace qc::lang
