// The scalar printer: precedence-aware parentheses over number::Form, glyphs by flavour.
#include "print/scalar.hpp"

#include <cctype>

namespace qc::print {

namespace {

using number::Form;
using Kind = Form::Kind;

// Binding strength of a form as written: a sum binds loosest, an atom tightest.
enum Level { level_sum = 1, level_product = 2, level_unary = 3, level_power = 4, level_atom = 5 };

Level level_of(const Form& f) {
  switch (f.kind) {
    case Kind::add: return level_sum;
    case Kind::mul:
    case Kind::div: return level_product;
    case Kind::neg: return level_unary;
    case Kind::decimal: return f.is_negative() ? level_unary : level_atom;
    case Kind::pow: return level_power;
    default: return level_atom;
  }
}

class Writer {
 public:
  explicit Writer(const ScalarStyle& style) : style_(style) {}

  std::string write(const Form& f, bool nested) {
    switch (f.kind) {
      case Kind::integer: return f.text;
      case Kind::decimal: return decimal(f);
      case Kind::pi: return latex() ? "\\pi" : ascii() ? "pi" : "π";
      case Kind::neg: return std::string("-").append(wrap(f.args[0], level_product, true));
      case Kind::add: return sum(f, nested);
      case Kind::mul: return product(f);
      case Kind::div: return quotient(f);
      case Kind::sqrt: return root(f.args[0], "2");
      case Kind::root: return root(f.args[0], f.text);
      case Kind::pow:
        if (latex()) return wrap(f.args[0], level_atom, true) + "^{" + write(f.args[1], true) + "}";
        return wrap(f.args[0], level_atom, true) + "^" + wrap(f.args[1], level_atom, true);
      case Kind::cos:
      case Kind::sin: {
        const char* name = f.kind == Kind::cos ? "cos" : "sin";
        if (latex()) return std::string("\\") + name + "\\left(" + write(f.args[0], true) + "\\right)";
        return std::string(name) + "(" + write(f.args[0], true) + ")";
      }
    }
    return {};
  }

 private:
  bool latex() const { return style_.flavour == Flavour::latex; }
  bool ascii() const { return style_.flavour == Flavour::ascii; }

  std::string parens(const std::string& s) { return latex() ? "\\left(" + s + "\\right)" : "(" + s + ")"; }

  // f written where at least `min` binding strength is needed.
  std::string wrap(const Form& f, Level min, bool nested) {
    std::string s = write(f, nested);
    return level_of(f) < min ? parens(s) : s;
  }

  std::string decimal(const Form& f) {
    std::string text = f.text;
    if (latex()) {
      if (auto e = text.find('e'); e != std::string::npos)
        text = text.substr(0, e) + " \\cdot 10^{" + text.substr(e + 1) + "}";
    }
    if (!f.approximate || !style_.mark_approximate) return text;
    if (latex()) return "\\approx " + text;
    return ascii() ? "~" + text : "≈" + text;
  }

  std::string sum(const Form& f, bool nested) {
    std::string plus = nested ? "+" : " + ", minus = nested ? "-" : " - ";
    std::string out = write(f.args[0], true);
    for (std::size_t i = 1; i < f.args.size(); ++i) {
      const Form& t = f.args[i];
      if (t.kind == Kind::neg)
        out += minus + wrap(t.args[0], level_product, true);
      else
        out += plus + wrap(t, level_product, true);
    }
    return out;
  }

  std::string product(const Form& f) {
    std::string out;
    for (std::size_t i = 0; i < f.args.size(); ++i) {
      const Form& a = f.args[i];
      std::string s = wrap(a, level_power, true);
      if (i > 0) {
        bool digit_next = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) != 0);
        if (ascii()) out += "*";
        else if (digit_next) out += latex() ? " \\cdot " : "·";
        else if (latex()) out += " ";
      }
      out += s;
    }
    return out;
  }

  std::string quotient(const Form& f) {
    if (latex()) return "\\frac{" + write(f.args[0], true) + "}{" + write(f.args[1], true) + "}";
    return wrap(f.args[0], level_product, true) + "/" + wrap(f.args[1], level_unary, true) ;
  }

  std::string root(const Form& radicand, const std::string& index) {
    std::string inner = write(radicand, true);
    if (latex()) return index == "2" ? "\\sqrt{" + inner + "}" : "\\sqrt[" + index + "]{" + inner + "}";
    if (ascii()) return index == "2" ? "sqrt(" + inner + ")" : wrap(radicand, level_atom, true) + "^(1/" + index + ")";
    std::string sign = index == "2" ? "√" : index == "3" ? "∛" : index == "4" ? "∜" : "";
    if (sign.empty()) return wrap(radicand, level_atom, true) + "^(1/" + index + ")";
    return sign + (level_of(radicand) < level_atom ? "(" + inner + ")" : inner);
  }

  const ScalarStyle& style_;
};

}  // namespace

std::string format_scalar(const number::Form& form, const ScalarStyle& style) {
  return Writer(style).write(form, false);
}

}  // namespace qc::print
