// The formula converter (Unicode in the document's notation to ASCII or LaTeX) and the layout of
// steps and counts. The LaTeX converter reads the formula as atoms — a character with the
// combining marks that follow it (q̌̄ is \bar{\check{q}}), a word, a superscript or subscript run —
// then joins them: '_' takes the next atom as a subscript, √ the bracket or atom after it.
#include "print/steps.hpp"

#include <array>

#include "lang/eval/commands.hpp"

namespace qc::print {

namespace {

// The next code point of `s` at `i` (advancing i), as its UTF-8 bytes.
std::string_view next_char(std::string_view s, std::size_t& i) {
  std::size_t start = i++;
  while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
  return s.substr(start, i - start);
}

std::string latex_escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\backslash "; break;
      case '#': case '$': case '%': case '&': case '_': case '{': case '}': out += '\\'; out += c; break;
      case '~': out += "\\sim "; break;
      case '^': out += "\\hat{}"; break;
      default: out += c;
    }
  }
  return out;
}

// Text inside \text{…} or \mathrm{…}: non-ASCII letters of a name (θ) are spelt by the converter.
std::string latex_name(std::string_view name, bool text);

struct Atom {
  enum class Kind { plain, open, close, space, underscore, root, superscript, subscript } kind = Kind::plain;
  std::string latex;
};

const std::pair<std::string_view, std::string_view> k_glyphs[] = {
    {"θ", "\\theta"}, {"ε", "\\varepsilon"}, {"π", "\\pi"}, {"α", "\\alpha"}, {"Ω", "\\Omega"},
    {"φ", "\\varphi"}, {"Σ", "\\sum"},      {"⟨", "\\langle "}, {"⟩", "\\rangle "}, {"‖", "\\|"},
    {"×", "\\times "}, {"·", "\\cdot "},     {"−", "-"},  {"↦", "\\mapsto "}, {"≈", "\\approx "},
    {"…", "\\ldots "}, {"°", "^\\circ "},
};
const std::pair<std::string_view, std::string_view> k_superscripts[] = {
    {"²", "2"}, {"³", "3"}, {"¹", "1"}, {"⁻", "-"}, {"ᵗ", "t"}, {"ⁿ", "n"}, {"ᵃ", "a"}, {"ᵀ", "T"},
};
const std::pair<std::string_view, std::string_view> k_subscripts[] = {
    {"₀", "0"}, {"₁", "1"}, {"₂", "2"}, {"₃", "3"}, {"ᵢ", "i"}, {"ⱼ", "j"}, {"ₖ", "k"},
};
constexpr std::string_view k_operators[] = {"cos", "sin", "tan", "acos", "asin", "atan", "atan2", "exp", "log",
                                            "ln", "matrix", "slerp", "unit", "Rot", "Trans", "R"};

template <std::size_t N>
const std::string_view* lookup(const std::pair<std::string_view, std::string_view> (&table)[N], std::string_view c) {
  for (const auto& [glyph, latex] : table)
    if (glyph == c) return &latex;
  return nullptr;
}

std::vector<Atom> atoms(std::string_view f) {
  std::vector<Atom> out;
  for (std::size_t i = 0; i < f.size();) {
    unsigned char c = static_cast<unsigned char>(f[i]);
    if (c == 0x01 || c == 0x03) {
      // a user's name or plain words, to their end mark
      std::size_t end = f.find(c == 0x01 ? '\x02' : '\x04', i + 1);
      if (end == std::string_view::npos) end = f.size();
      std::string_view inner = f.substr(i + 1, end - i - 1);
      out.push_back({Atom::Kind::plain, (c == 0x01 ? "\\mathrm{" : "\\ \\text{") + latex_name(inner, c == 0x03) + "}"});
      i = end + 1;
      continue;
    }
    if (std::isalpha(c)) {
      std::size_t start = i;
      while (i < f.size() && (std::isalnum(static_cast<unsigned char>(f[i])))) ++i;
      std::string_view word = f.substr(start, i - start);
      bool op = false;
      for (std::string_view o : k_operators) op = op || o == word;
      const bool standard = word == "cos" || word == "sin" || word == "tan" || word == "exp" || word == "log" ||
                            word == "ln";
      if (standard) {
        out.push_back({Atom::Kind::plain, "\\" + std::string(word) + " "});
      } else if (op && word != "R") {
        out.push_back({Atom::Kind::plain, "\\mathop{\\mathrm{" + std::string(word) + "}}"});
      } else {
        // single letters (a product "ab" is two), each its own atom so that marks apply to one
        for (char l : word) out.push_back({Atom::Kind::plain, std::string(1, l)});
      }
      continue;
    }
    std::string_view ch = next_char(f, i);
    if (ch == "\u0302" || ch == "\u0304" || ch == "\u030C") {
      const char* accent = ch == "\u0302" ? "\\hat{" : ch == "\u0304" ? "\\bar{" : "\\check{";
      if (!out.empty()) out.back().latex = accent + out.back().latex + "}";
      continue;
    }
    if (const auto* s = lookup(k_superscripts, ch)) {
      if (!out.empty() && out.back().kind == Atom::Kind::superscript) out.back().latex += *s;
      else out.push_back({Atom::Kind::superscript, std::string(*s)});
      continue;
    }
    if (const auto* s = lookup(k_subscripts, ch)) {
      if (!out.empty() && out.back().kind == Atom::Kind::subscript) out.back().latex += *s;
      else out.push_back({Atom::Kind::subscript, std::string(*s)});
      continue;
    }
    if (const auto* g = lookup(k_glyphs, ch)) {
      out.push_back({Atom::Kind::plain, std::string(*g)});
      continue;
    }
    if (ch == "√") out.push_back({Atom::Kind::root, ""});
    else if (ch == "(") out.push_back({Atom::Kind::open, "("});
    else if (ch == ")") out.push_back({Atom::Kind::close, ")"});
    else if (ch == " ") out.push_back({Atom::Kind::space, " "});
    else if (ch == "_") out.push_back({Atom::Kind::underscore, ""});
    else if (ch.size() == 1) out.push_back({Atom::Kind::plain, latex_escaped(ch)});
    else out.push_back({Atom::Kind::plain, "\\text{?}"});  // a glyph without a spelling (none is used)
  }
  return out;
}

// Joins atoms from `i` to the end, or to the ')' closing a bracket opened before `i`.
std::string join(const std::vector<Atom>& a, std::size_t& i, bool to_close) {
  std::string out;
  while (i < a.size()) {
    const Atom& t = a[i];
    if (t.kind == Atom::Kind::close && to_close) return out;
    ++i;
    switch (t.kind) {
      case Atom::Kind::superscript: out += "^{" + t.latex + "}"; break;
      case Atom::Kind::subscript: out += "_{" + t.latex + "}"; break;
      case Atom::Kind::underscore:
        if (i < a.size()) out += "_{" + a[i++].latex + "}";
        break;
      case Atom::Kind::root:
        if (i < a.size() && a[i].kind == Atom::Kind::open) {
          ++i;
          std::string inner = join(a, i, true);
          if (i < a.size()) ++i;  // the ')'
          out += "\\sqrt{" + inner + "}";
        } else if (i < a.size() && a[i].latex == "\\langle ") {
          // √⟨v, v⟩: to the matching ⟩
          std::string inner;
          while (i < a.size() && a[i].latex != "\\rangle ") inner += a[i++].latex;
          if (i < a.size()) inner += a[i++].latex;
          out += "\\sqrt{" + inner + "}";
        } else if (i < a.size()) {
          out += "\\sqrt{" + a[i++].latex + "}";
        }
        break;
      case Atom::Kind::open: {
        std::string inner = join(a, i, true);
        bool closed = i < a.size();
        if (closed) ++i;
        out += "(" + inner + (closed ? ")" : "");
        break;
      }
      default: out += t.latex;
    }
  }
  return out;
}

std::string to_latex(std::string_view f) {
  std::vector<Atom> a = atoms(f);
  std::string out;
  for (std::size_t i = 0; i < a.size();) {
    out += join(a, i, false);
    if (i < a.size()) out += a[i++].latex;  // an unmatched ')'
  }
  return out;
}

// In \text{…} a Greek letter is $\theta$; in \mathrm{…} it stands as itself. An apostrophe is
// the document's (the lecture's "document's"), kept as one.
std::string latex_name(std::string_view name, bool text) {
  std::string out;
  for (std::size_t i = 0; i < name.size();) {
    std::string_view ch = next_char(name, i);
    if (const auto* g = lookup(k_glyphs, ch)) {
      if (text) out.append("$").append(*g).append("$");
      else out.append(*g).append(" ");
    } else if (ch == "'") {
      out += text ? "'" : "\\prime ";
    } else if (text && ch == "^") {
      out += "\\textasciicircum{}";
    } else if (text && ch == "~") {
      out += "\\textasciitilde{}";
    } else if (text && ch == "\\") {
      out += "\\textbackslash{}";
    } else if (ch.size() == 1) {
      out += latex_escaped(ch);
    } else {
      out += "?";
    }
  }
  return out;
}

std::string strip_marks(std::string_view f) {
  std::string out;
  for (char c : f)
    if (c < 0x01 || c > 0x04) out += c;
  return out;
}

// ASCII: the spellings of :help (lang::ascii_text), after the glyphs only formulas use.
std::string to_ascii(std::string_view f) {
  static const std::pair<std::string_view, std::string_view> extra[] = {
      {"₀", "0"}, {"₁", "1"}, {"₂", "2"}, {"₃", "3"}, {"ᵢ", "i"}, {"ⱼ", "j"}, {"ₖ", "k"},
      {"Σ", "sum "}, {"Ω", "Omega"}, {"ⁿ", "^n"}, {"√⟨v, v⟩", "sqrt(<v, v>)"},
  };
  std::string s = strip_marks(f);
  for (const auto& [glyph, ascii] : extra)
    for (std::size_t p; (p = s.find(glyph)) != std::string::npos;) s.replace(p, glyph.size(), ascii);
  return lang::ascii_text(s);
}

// Code points a terminal shows, for aligning the rows of a matrix under its first.
std::size_t width(std::string_view s) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < s.size();) {
    std::string_view ch = next_char(s, i);
    if (ch != "\u0302" && ch != "\u0304" && ch != "\u030C") ++w;
  }
  return w;
}

// A step is one line: its value is not wrapped the way a long result is.
std::string value_text(const lang::Value& v, const Style& style) {
  Style one_line = style;
  one_line.wrap = false;
  return format_value(v, one_line);
}

}  // namespace

std::string omitted_text(std::size_t omitted) {
  std::string text = std::to_string(omitted);
  return text.append(omitted == 1 ? " more step not shown" : " more steps not shown");
}

std::string format_formula(std::string_view formula, Flavour flavour) {
  switch (flavour) {
    case Flavour::ascii: return to_ascii(formula);
    case Flavour::latex: return to_latex(formula);
    default: return strip_marks(formula);
  }
}

std::string format_steps_text(const lang::StatementTrace& trace, const Style& style) {
  const std::vector<lang::Step>& steps = trace.steps;
  std::string out;
  int n = 0;
  for (const lang::Step& s : steps) {
    std::string line = std::string(2 + 3 * static_cast<std::size_t>(s.depth), ' ') + std::to_string(++n) + ". " +
                       format_formula(s.formula, style.flavour);
    if (s.value) {
      line += " = ";
      std::string v = value_text(*s.value, style);
      // a matrix's later rows under its first
      std::string pad(width(line), ' ');
      for (std::size_t p = 0; (p = v.find('\n', p)) != std::string::npos; p += pad.size() + 1) v.insert(p + 1, pad);
      line += v;
    }
    out += line + "\n";
  }
  if (trace.omitted > 0)
    out += "  " + std::string(style.flavour == Flavour::ascii ? "... " : "… ") + omitted_text(trace.omitted) + "\n";
  return out;
}



std::string format_steps_latex(const lang::StatementTrace& trace, const Style& style) {
  const std::vector<lang::Step>& steps = trace.steps;
  std::string out = "\\begin{aligned}";
  int n = 0;
  for (const lang::Step& s : steps) {
    if (n > 0) out += " \\\\ ";
    // \kern, not \quad: \quad is a macro, and a long derivation would pass KaTeX's limit of
    // 1000 macro expansions
    out += "&\\text{" + std::to_string(++n) + ".}\\kern1em ";
    if (s.depth > 0) out += "\\kern" + std::to_string(s.depth) + "em ";
    out += format_formula(s.formula, Flavour::latex);
    if (s.value) out += " = " + value_text(*s.value, style);
  }
  if (trace.omitted > 0) out += " \\\\ &\\ldots\\ \\text{" + omitted_text(trace.omitted) + "}";
  return out + "\\end{aligned}";
}

std::string format_steps_json(const lang::StatementTrace& trace, const Style& style) {
  const std::vector<lang::Step>& steps = trace.steps;
  std::string out = "[";
  for (const lang::Step& s : steps) {
    if (out.size() > 1) out += ", ";
    out += "{\"formula\": " + json_string(strip_marks(s.formula)) +
           ", \"value\": " + (s.value ? format_json(*s.value, style) : std::string("null"));
    if (s.depth > 0) out += ", \"depth\": " + std::to_string(s.depth);
    out += "}";
  }
  out += "]";
  if (trace.omitted > 0) out += ", \"steps_omitted\": " + std::to_string(trace.omitted);
  return out;
}

std::string format_cost_text(const algebra::OpCounts& counts, Flavour flavour) {
  std::string text = "cost: " + algebra::describe(counts);
  return flavour == Flavour::latex ? "\\text{" + text + "}" : text;
}

std::string format_cost_json(const algebra::OpCounts& c) {
  return "{\"mul\": " + std::to_string(c.mul) + ", \"add\": " + std::to_string(c.add) +
         ", \"div\": " + std::to_string(c.div) + ", \"sqrt\": " + std::to_string(c.sqrt) +
         ", \"trig\": " + std::to_string(c.trig) + "}";
}

}  // namespace qc::print
