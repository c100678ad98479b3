// The parser: a hand-written recursive descent over the lexer's tokens, one function per rule of
// grammar/quatcalc.ebnf. It never prints and never makes numbers: errors come back as Invalid
// statements (one diagnostic each), literals as text.
#pragma once

#include <functional>
#include <vector>

#include "diag/source.hpp"
#include "lang/ast.hpp"

namespace qc::lang {

// Brackets, signs, '√' and '^' exponents nested deeper than this are rejected, which bounds the
// parser's recursion.
inline constexpr int max_nesting = 200;
// Trees taller than this are rejected (a chain like 1+1+…+1 has no nesting but is as tall as it is
// long), which bounds the recursion of anything that walks the tree, the dump included.
inline constexpr int max_height = 1000;

struct ParseResult {
  std::vector<Stmt> statements;
  // The input ended inside an open '(' or '[', or right after an operator that wants an operand
  // ("1 +"; the last statement is then Invalid, "found end of input"): a REPL reads another line
  // and parses again instead of reporting it.
  bool incomplete = false;
};

ParseResult parse(const diag::Source& source);

// The same statements one at a time, each handed to `each` as soon as it is parsed (a script
// runs as it is read, and each statement's tree is freed after it); parsing stops when `each`
// returns false. Returns ParseResult::incomplete's flag.
bool parse_each(const diag::Source& source, const std::function<bool(Stmt&)>& each);

}  // namespace qc::lang
