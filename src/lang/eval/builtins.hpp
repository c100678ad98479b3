// The registry of built-in functions and constants: one table read by the evaluator, :help,
// tab completion, the man-page check and the test that runs every example.
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang/eval/value.hpp"

namespace qc::lang {

class Session;

// A set of the kinds of Value a parameter accepts, one bit a Kind.
using KindSet = unsigned;
constexpr KindSet kinds(Kind k) { return 1u << static_cast<unsigned>(k); }
// "a scalar", "a scalar or a quaternion", "a scalar, a vector, a quaternion or a dual quaternion"
std::string kinds_text(KindSet set);

// One parameter, as its built-in's declaration states it.
struct Parameter {
  std::string name;
  KindSet accepts = 0;
  bool optional = false;  // p?: may be left out, as may every parameter after it
  bool variadic = false;  // p...: the last parameter, taken any number of times (none too)
  bool bindings = false;  // p=...: variadic, and an argument may be written name = value, which is
                          // the two arguments name and value (subs(e, a = 1/2) is subs(e, a, 1/2))
};

// How the evaluator calls a built-in: with its arguments' values (every ordinary function), or as
// a special form that evaluates its one argument itself — under step recording (steps(expr)) or
// under a count scope of its own (cost(expr)).
enum class SpecialForm { none, steps, cost };

// The worked steps of a built-in's call (steps.hpp): written with the call's arguments and value,
// the user's expressions for the arguments and the row's own definition at hand.
class StepWriter;
using StepsHook = void (*)(StepWriter& writer, std::span<const Value> args, const Value& result);

// The libraries of :help functions, one a topic. Steps read it: the scalar functions and the
// teaching forms record none of their own.
enum class Library {
  parts,
  products,
  rotations,
  motions,
  matrices,
  interpolation,
  scalars,
  symbols,
  teaching,
  pictures
};

// What a library of built-ins writes, one row a function (as a Lua library writes its
// luaL_Reg array). The declaration states the name and the parameters once, with the kinds each
// accepts:
//   "rot(axis: vector, θ: scalar)", "slerp(q0: rotation, q1: rotation, t: scalar)",
//   "draw(x: any, more...: any)", "pow(x: algebraic, t: scalar)", "f(x: scalar, n?: scalar)"
// A parameter `p=...: kinds` is variadic and takes name = value arguments as well.
// Kinds: scalar vector quaternion dual matrix string record bool, joined with |; rotation is
// scalar|quaternion, transform scalar|quaternion|dual, algebraic scalar|vector|quaternion|dual,
// any every kind. The evaluator checks the arity and every argument's kind against it before the
// call, so `call` may take std::get of the kinds it declared.
struct BuiltinRow {
  std::string_view declaration;
  std::string_view summary;     // one line
  std::string_view definition;  // in the document's notation
  std::string_view example;     // an expression a test evaluates …
  std::string_view result;      // … and the text it must print (unicode, pair notation)
  Value (*call)(std::span<const Value> args, Session& session);
  SpecialForm form = SpecialForm::none;
  StepsHook steps = nullptr;  // none: one step, the signature and the value
};

// A library: a topic of :help functions and its rows.
struct BuiltinLibrary {
  Library id;
  std::string_view title;
  std::span<const BuiltinRow> rows;
};

// A built-in as the registry holds it: its row with the declaration read once.
struct Builtin {
  std::string name;
  std::vector<Parameter> params;
  int min_args = 0;
  int max_args = 0;          // k_unbounded with a variadic parameter
  std::string signature;     // "rot(axis, θ)": the declaration without its kinds
  std::string_view library;  // its library's title
  Library topic = Library::parts;
  std::string_view summary;
  std::string_view definition;
  std::string_view example;
  std::string_view result;
  Value (*call)(std::span<const Value> args, Session& session);
  SpecialForm form = SpecialForm::none;
  StepsHook steps = nullptr;

  static constexpr int k_unbounded = 1 << 20;
  // The parameter argument i is checked against (the variadic one for every i past it).
  const Parameter& parameter(std::size_t i) const { return params[std::min(i, params.size() - 1)]; }
};

// The libraries of their own files (a table each, as a Lua library is a luaL_Reg array).
std::span<const BuiltinRow> teaching_builtins();  // teaching.cpp: steps, cost, compare

// Reads a declaration: the name, its parameters and kinds. A malformed one throws
// std::invalid_argument naming it (a test reads every row).
Builtin declare(const BuiltinRow& row, std::string_view library);

struct Constant {
  std::string_view name;
  std::string_view summary;
  Value (*make)(Session& session);
};

// The axis sequences euler and fromeuler take: the twelve Tait–Bryan and proper Euler sequences,
// upper case intrinsic, lower case extrinsic (for Tab completion; a test checks that each is
// accepted).
std::span<const std::string_view> euler_sequences();

// The libraries of their own files (pictures.cpp), which k_libraries lists.
std::span<const BuiltinRow> picture_builtins();

// Every library, in the order of :help functions, and every built-in in it, read at first use.
std::span<const BuiltinLibrary> builtin_libraries();
// The libraries written in files of their own (lang/eval/symbols.cpp).
std::span<const BuiltinRow> symbol_builtins();
std::span<const Builtin> builtins();
std::span<const Constant> constants();
const Builtin* find_builtin(std::string_view name);
const Constant* find_constant(std::string_view name);

}  // namespace qc::lang
