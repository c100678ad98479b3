// The worked steps of the document's operations: given an operation, its operands and its result,
// the records {formula, value} a teacher writes on the board — the formula with symbols, the
// operands' values, each intermediate value on its own line, the result. The evaluator calls these
// after it has computed a result (only while the session records steps); the intermediates are
// computed again here with counting paused, so steps never change a statement's cost.
//
// The registry is the one source: a built-in's row names its steps hook (steps::rot, …) and its
// library, and the operators' steps are a table keyed by (operator, promoted kind). Operands are
// named as the user wrote them (q, x, q x, q⁻¹), and the formulas' letters are the lecture's,
// changed where one would clash with a name of the user's.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "lang/ast.hpp"
#include "lang/eval/builtins.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

// The user's expressions of an operation as written: each operand's ("q", "x", "q x") and the
// whole one's ("q x q⁻¹"); empty where one was too long to name a value by.
struct Written {
  std::vector<std::string> operands;
  std::string whole;
};

// Writes the steps of one operation at a depth (the evaluator's call depth).
class StepWriter {
 public:
  StepWriter(Session& session, int depth, const Written& written, const Builtin* builtin = nullptr)
      : session_(session), depth_(depth), written_(written), builtin_(builtin) {}
  // One step; the minus sign of a formula is written '-', as values print it.
  void add(std::string formula, Value value);
  // Operand i as the user wrote it ("q", "q x"), to name its value; `fallback` when it was not
  // written simply.
  std::string operand(std::size_t i, const std::string& fallback) const;
  // Operand i as a factor inside a formula: in parentheses when it has an operator or a space
  // ("(q x)⁻¹"), unless it is bracketed already.
  std::string factor(std::size_t i, const std::string& fallback) const;
  // The whole expression as written, or `fallback`.
  std::string whole(const std::string& fallback) const;
  // The row's definition, or its part-th piece when it has several separated by "; ".
  std::string definition(std::size_t part = 0) const;
  // The first set of letters of which none is a name of the user's (a variable, a function, or a
  // name in the operands); the last set when every one clashes.
  std::vector<std::string> letters(std::initializer_list<std::vector<std::string>> choices) const;
  Session& session() { return session_; }

 private:
  Session& session_;
  int depth_;
  const Written& written_;
  const Builtin* builtin_;
};

// a op b = result, for the operators of the algebra (comparisons show nothing).
void record_binary(Session& session, int depth, BinaryOp op, const Value& a, const Value& b, const Value& result,
                   const Written& written);
// name(args) = result, for a built-in: its row's hook, or its signature and value; the scalar
// functions and the teaching forms show nothing.
void record_call(Session& session, int depth, const Builtin& builtin, std::span<const Value> args, const Value& result,
                 const Written& written);

// The hooks the built-in rows name.
namespace steps {
void conj(StepWriter& w, std::span<const Value> args, const Value& result);
void qconj(StepWriter& w, std::span<const Value> args, const Value& result);
void dconj(StepWriter& w, std::span<const Value> args, const Value& result);
void norm(StepWriter& w, std::span<const Value> args, const Value& result);
void norm2(StepWriter& w, std::span<const Value> args, const Value& result);
void unit(StepWriter& w, std::span<const Value> args, const Value& result);
void inv(StepWriter& w, std::span<const Value> args, const Value& result);
void dot(StepWriter& w, std::span<const Value> args, const Value& result);
void cross(StepWriter& w, std::span<const Value> args, const Value& result);
void rot(StepWriter& w, std::span<const Value> args, const Value& result);
void rotate(StepWriter& w, std::span<const Value> args, const Value& result);
void transform(StepWriter& w, std::span<const Value> args, const Value& result);
void trans(StepWriter& w, std::span<const Value> args, const Value& result);
void point(StepWriter& w, std::span<const Value> args, const Value& result);
void matrix(StepWriter& w, std::span<const Value> args, const Value& result);
void slerp(StepWriter& w, std::span<const Value> args, const Value& result);
void dh(StepWriter& w, std::span<const Value> args, const Value& result);
void mdh(StepWriter& w, std::span<const Value> args, const Value& result);
void exp(StepWriter& w, std::span<const Value> args, const Value& result);
void log(StepWriter& w, std::span<const Value> args, const Value& result);
void euler(StepWriter& w, std::span<const Value> args, const Value& result);
void fromvectors(StepWriter& w, std::span<const Value> args, const Value& result);
void lmatrix(StepWriter& w, std::span<const Value> args, const Value& result);
void rmatrix(StepWriter& w, std::span<const Value> args, const Value& result);
}  // namespace steps

}  // namespace qc::lang
