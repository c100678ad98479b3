// The registry of built-in functions and constants: one table read by the evaluator, :help,
// tab completion, the man-page check and the test that runs every example.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "lang/eval/value.hpp"

namespace qc::lang {

class Session;

struct Builtin {
  std::string_view name;
  int min_args;
  int max_args;
  std::string_view signature;   // "rot(axis, θ)"
  std::string_view summary;     // one line
  std::string_view definition;  // in the document's notation
  std::string_view example;     // an expression a test evaluates …
  std::string_view result;      // … and the text it must print (unicode, pair notation)
  Value (*call)(std::span<const Value> args, Session& session);
};

struct Constant {
  std::string_view name;
  std::string_view summary;
  Value (*make)(Session& session);
};

std::span<const Builtin> builtins();
std::span<const Constant> constants();
const Builtin* find_builtin(std::string_view name);
const Constant* find_constant(std::string_view name);

}  // namespace qc::lang
