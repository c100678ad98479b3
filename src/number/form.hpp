// A small symbolic tree describing how to write a number: the number engine builds it from
// Calcium's exact value (canonical radical form), the printers in src/print turn it into unicode,
// ascii or LaTeX text with precedence-aware parentheses. Keeping it apart from both means the
// printed text never depends on Calcium's own printer, and printers never see Calcium.
#pragma once

#include <string>
#include <vector>

namespace qc::number {

struct Form {
  enum class Kind {
    integer,  // text: decimal digits, no sign
    neg,      // args[0], negated
    add,      // args: two or more terms; a term that is `neg` reads as subtraction
    mul,      // args: factors written side by side (2√2, 3π)
    div,      // args[0] / args[1]
    sqrt,     // √args[0]
    root,     // args[0] ^ (1/text): text is the index, e.g. "3"
    pow,      // args[0] ^ args[1] (an integer exponent)
    pi,       // π
    cos,      // cos(args[0]), args[0] an angle form such as π/16: for algebraic numbers with no
              // radical form Calcium finds
    sin,      // sin(args[0]), likewise (the lecture's sin θ/2)
    decimal,  // text: a decimal numeral (may start with '-'); approximate says it is rounded
    symbol,   // text: a symbol's name as declared (θ, v, q); args[0], if any, its integer
              // subscript (v₁). A form with a symbol in it prints as an expression in symbols.
  };
  Kind kind = Kind::integer;
  std::string text;
  std::vector<Form> args;
  bool approximate = false;

  static Form integer(std::string digits) { return Form{Kind::integer, std::move(digits), {}, false}; }
  static Form make(Kind kind, std::vector<Form> args, std::string text = {}) {
    return Form{kind, std::move(text), std::move(args), false};
  }
  bool is_negative() const { return kind == Kind::neg || (kind == Kind::decimal && !text.empty() && text[0] == '-'); }
  bool is_zero() const { return kind == Kind::integer && text == "0"; }
};

}  // namespace qc::number
