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

// The built-in functions by topic, for :help functions: a title and the names in it, separated by
// spaces; every built-in is in exactly one group (a test checks it).
struct BuiltinGroup {
  std::string_view title;
  std::string_view names;
};

// The axis sequences euler and fromeuler take: the twelve Tait–Bryan and proper Euler sequences,
// upper case intrinsic, lower case extrinsic (for Tab completion; a test checks that each is
// accepted).
std::span<const std::string_view> euler_sequences();

std::span<const Builtin> builtins();
std::span<const BuiltinGroup> builtin_groups();
std::span<const Constant> constants();
const Builtin* find_builtin(std::string_view name);
const Constant* find_constant(std::string_view name);

}  // namespace qc::lang
