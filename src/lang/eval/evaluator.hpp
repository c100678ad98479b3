// The evaluator: walks an expression's AST and returns its Value. It never formats; an error
// throws EvalError carrying the span of the node that failed (and the source that span is in,
// which for a user function's body is the text that defined it).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "diag/source.hpp"
#include "lang/ast.hpp"
#include "lang/eval/session.hpp"

namespace qc::lang {

struct Builtin;

// Where an error inside a user function's body was reached from: one call a level, innermost first.
struct EvalNote {
  std::shared_ptr<const diag::Source> source;
  diag::Span span;
  std::string message;
};

struct EvalError {
  std::shared_ptr<const diag::Source> source;
  diag::Span span;
  std::string message;
  bool interrupted = false;  // stopped by Ctrl-C, not by the input
  // Ctrl-C or a limit of the whole statement (max_eval_depth, max_eval_steps): reported where the
  // statement's outermost user call is, not inside the body it stopped in.
  bool whole_statement = false;
  std::vector<EvalNote> notes = {};
};

class Evaluator {
 public:
  Evaluator(Session& session, std::shared_ptr<const diag::Source> source);
  // The value of a statement's expression; under :angles deg an angle from euler, angle, rotvec or
  // screw keeps its mark, to print in degrees.
  Value evaluate(const Expr& expr);
  // evaluate() for a statement: its trace on the Session starts afresh, and it records steps under
  // :steps on and its operation counts under :cost on (trace.hpp).
  Value evaluate_statement(const Expr& expr);

 private:
  // An operand's value: without Degrees marks, which only a statement's own value keeps.
  Value eval(const Expr& expr);
  Value eval_marked(const Expr& expr);
  Value eval_name(const Expr& expr, const Name& name);
  Value eval_unary(const Expr& expr, const Unary& unary);
  Value apply_unary(const Expr& expr, const Unary& unary, const Value& x);
  Value eval_binary(const Expr& expr, const Binary& binary);
  Value eval_call(const Expr& expr, const Call& call);
  Value eval_special(const Call& call, const Builtin& b);
  Value eval_member(const Expr& expr, const Member& member);
  Value eval_member_of(Value object, const Member& member);
  std::string written(const Expr& expr) const;
  std::string call_text(const Expr& expr, const Call& call) const;
  Quaternion quaternion_of(const std::vector<Value>& items, std::size_t at) const;
  Value eval_tuple(const Expr& expr, const Tuple& tuple);
  Value eval_bracket(const Expr& expr, const Bracket& bracket);
  Value eval_matrix(const Expr& expr, const Bracket& bracket);
  [[noreturn]] void fail(diag::Span span, std::string message) const;
  void check_interrupt(const Expr& expr) const;  // throws "interrupted" once SIGINT has come

  Session& session_;
  std::shared_ptr<const diag::Source> source_;
  // the parameters of the user function whose body this evaluator runs (a body sees only its
  // own parameters and the session's variables)
  const std::map<std::string, Value>* params_ = nullptr;
  int call_depth_ = 0;
  struct Budget {
    int depth = 0;
    long steps = 0;
    std::uintptr_t stack_base = 0;  // the frame of the statement's evaluate()
  };
  void spend(const Expr& expr);
  Budget own_budget_;
  Budget* budget_ = &own_budget_;  // a function body's evaluator spends its caller's
};

// Names close to `name` among variables, functions, built-ins and constants, for "did you mean".
std::string suggest(const Session& session, const std::string& name, bool functions);

}  // namespace qc::lang
