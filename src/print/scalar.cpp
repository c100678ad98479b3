// The scalar printer: precedence-aware parentheses over number::Form, glyphs by flavour.
#include "print/scalar.hpp"

#include <cctype>
#include <string_view>

#include "lang/greek.hpp"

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

// Whether a form has a symbol in it: such a form prints as an expression in symbols, with spaced
// sums at every level, a space between letters (a b), and powers as superscripts (a²).
bool symbolic(const Form& f) {
  if (f.kind == Kind::symbol) return true;
  for (const Form& a : f.args)
    if (symbolic(a)) return true;
  return false;
}

using Letter = lang::GreekLetter;
constexpr const auto& k_greek = lang::k_greek_letters;
constexpr std::string_view k_subscripts[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
constexpr std::string_view k_superscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

// A symbol's name and subscript digits: the name's own trailing subscripts (x₁ typed as such)
// and the declared index (v₁ of sym v : vector).
void split_name(const Form& f, std::string& base, std::string& digits) {
  base = f.text;
  for (bool found = true; found;) {
    found = false;
    for (int d = 0; d < 10; ++d)
      if (base.size() > k_subscripts[d].size() && std::string_view(base).ends_with(k_subscripts[d])) {
        base.erase(base.size() - k_subscripts[d].size());
        digits.insert(digits.begin(), static_cast<char>('0' + d));
        found = true;
      }
  }
  if (!f.args.empty()) digits += f.args[0].text;
}

std::string spelt(const std::string& name, bool latex) {
  std::string out;
  std::size_t letters = 0;
  for (std::size_t i = 0; i < name.size();) {
    bool found = false;
    for (const Letter& l : k_greek)
      if (std::string_view(name).substr(i).starts_with(l.glyph)) {
        out += latex ? std::string(l.latex) + " " : std::string(l.ascii);
        i += l.glyph.size();
        found = true;
        break;
      }
    if (!found) out += name[i++];
    ++letters;
  }
  if (latex) {
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (letters > 1 && out.find('\\') == std::string::npos) out = "\\mathit{" + out + "}";
  }
  return out;
}

// The last code point of s is a subscript or superscript digit (v₁, a²): a letter may follow it
// without a space.
bool ends_in_script(const std::string& s) {
  for (const auto* table : {k_subscripts, k_superscripts})
    for (int d = 0; d < 10; ++d)
      if (std::string_view(s).ends_with(table[d])) return true;
  return false;
}

class Writer {
 public:
  explicit Writer(const ScalarStyle& style) : style_(style) {}

  std::string write(const Form& f, bool nested) {
    switch (f.kind) {
      case Kind::integer: return f.text;
      case Kind::symbol: return symbol(f);
      case Kind::decimal: return decimal(f);
      case Kind::pi: return latex() ? "\\pi" : ascii() ? "pi" : "π";
      case Kind::neg: return std::string("-").append(wrap(f.args[0], level_product, true));
      case Kind::add: return sum(f, nested);
      case Kind::mul: return product(f);
      case Kind::div: return quotient(f);
      case Kind::sqrt: return root(f.args[0], "2");
      case Kind::root: return root(f.args[0], f.text);
      case Kind::pow:
        if (!latex() && !ascii() && symbolic(f) && f.args[1].kind == Kind::integer) {
          std::string power;
          for (char c : f.args[1].text) power += k_superscripts[c - '0'];
          return wrap(f.args[0], level_atom, true) + power;
        }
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

  std::string symbol(const Form& f) {
    std::string base, digits;
    split_name(f, base, digits);
    // the dual part's aε, qε₁ as the lecture writes them: a_ε, q_{ε,1} (aε would read as a product)
    if (latex() && base.size() > std::string_view("ε").size() && std::string_view(base).ends_with("ε")) {
      base.erase(base.size() - std::string_view("ε").size());
      return spelt(base, true) + "_{\\varepsilon" + (digits.empty() ? "" : "," + digits) + "}";
    }
    if (latex()) return spelt(base, true) + (digits.empty() ? "" : "_{" + digits + "}");
    if (ascii()) return spelt(base, false) + digits;
    std::string out = base;
    for (char c : digits) out += k_subscripts[c - '0'];
    return out;
  }

  std::string sum(const Form& f, bool nested) {
    if (symbolic(f)) nested = false;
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
    if (symbolic(f)) return symbolic_product(f);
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

  // a b, v₁u₁, 2a, 2(v₂u₃ - v₃u₂), cos(θ/2) sin(θ/2), √2 a; ascii a*b; LaTeX a b.
  std::string symbolic_product(const Form& f) {
    std::string out;
    for (std::size_t i = 0; i < f.args.size(); ++i) {
      const Form& a = f.args[i];
      std::string s = wrap(a, level_power, true);
      if (i > 0) {
        bool digit_next = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) != 0);
        const Form& left = f.args[i - 1];
        if (ascii()) out += "*";
        else if (digit_next) out += latex() ? " \\cdot " : "·";
        else if (latex()) out += " ";
        else if (left.kind != Kind::integer && !ends_in_script(out) && !(out.back() == ')' && s[0] == '(')) out += " ";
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
