// The syntax tree the parser builds and the evaluator walks. Nodes own their children through
// unique_ptr and carry the span of their whole text (a parenthesised expression's span includes
// the parentheses), so a runtime error can point at the exact subexpression. Number literals stay
// text: the parser never makes numbers, the evaluator does.
//
// Depth is bounded by the parser (max_nesting and max_height in lang/parser.hpp), so recursive
// walks over a tree from parse() cannot exhaust the stack.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "diag/diagnostic.hpp"
#include "diag/source.hpp"

namespace qc::lang {

enum class UnaryOp {
  neg,
  plus,
  sqrt /* prefix √x */,
  cube_root /* ∛x */,
  fourth_root /* ∜x */,
  degree /* postfix x° */
};
enum class BinaryOp {
  add, sub, mul /* '*', '·' and implicit */, div, pow, cross /* '×' */,
  eq /* == */, ne /* != */, same_rotation /* ~=: equal up to sign */
};

// The names the AST dump uses: "neg" "plus" "sqrt" "cbrt" "root4" "deg", and "+" "-" "*" "/" "^" "×" "==" "!="
// "~=".
std::string_view name(UnaryOp op);
std::string_view name(BinaryOp op);

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct NumberLit {
  std::string text;  // exactly as written: "3.25", ".5", "1e-3"
};

struct StringLit {
  std::string text;  // between the quotes, as written
};

struct Name {
  std::string name;  // pi, π, i, j, k, eps, ε, deg, ans and user names alike
};

struct Unary {
  UnaryOp op;
  ExprPtr operand;
};

struct Binary {
  BinaryOp op;
  ExprPtr lhs;
  ExprPtr rhs;
  bool implicit = false;  // implicit multiplication, as in 2i
};

struct Call {
  std::string callee;
  diag::Span callee_span;
  std::vector<ExprPtr> args;
  // The arguments written name = value (subs(e, a = 1/2)): for each, the index of its name, a Name
  // in args, whose value is the argument after it. Only a parameter declared to take bindings
  // accepts them (the evaluator checks).
  std::vector<std::size_t> bound;
};

// x.name: a component of a vector (x, y, z) or quaternion (w, x, y, z), or a field of a record.
struct Member {
  ExprPtr object;
  std::string name;
  diag::Span name_span;
};

// (a, b, ...): two or more items; (x) is just x.
struct Tuple {
  std::vector<ExprPtr> items;
};

// [a, b, ...]: one or more items, nested brackets allowed.
struct Bracket {
  std::vector<ExprPtr> items;
};

struct Expr {
  using Node = std::variant<NumberLit, StringLit, Name, Unary, Binary, Call, Member, Tuple, Bracket>;
  diag::Span span;
  Node node;
};

struct ExprStmt {
  ExprPtr expr;
};

// x = expr
struct Assign {
  std::string name;
  diag::Span name_span;
  ExprPtr value;
};

// f(x, y) = expr
struct FunctionDef {
  std::string name;
  diag::Span name_span;
  std::vector<std::string> params;
  std::vector<diag::Span> param_spans;
  ExprPtr body;
};

// ":digits 20" is name "digits" and args {"20"}; the parser does not check the name.
struct Command {
  std::string name;
  diag::Span name_span;
  std::vector<std::string> args;
  std::vector<diag::Span> arg_spans;
};

// sym a b θ, sym v u : vector: declares symbols (a scalar each, or a vector, quaternion or dual
// quaternion of symbols, by the word after ':', which the parser does not check).
struct SymDecl {
  std::vector<std::string> names;
  std::vector<diag::Span> name_spans;
  std::string kind;  // empty for scalars
  diag::Span kind_span;
};

// A statement that failed to parse, kept in its place so later statements still run in order.
struct Invalid {
  diag::Diagnostic diagnostic;
};

struct Stmt {
  diag::Span span;
  std::variant<ExprStmt, Assign, FunctionDef, Command, SymDecl, Invalid> node;
};

}  // namespace qc::lang
