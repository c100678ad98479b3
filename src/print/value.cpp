// Value printers. The structure (tuples, the 0 zero-vector rule, sum-notation terms) is written
// once here; the flavour only changes glyphs through format_scalar and the few symbols below.
#include "print/value.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include "algebra/rotation.hpp"

namespace qc::print {

namespace {

using lang::DualQuaternion;
using lang::Kind;
using lang::Quaternion;
using lang::Value;
using lang::Vector3;
using number::Number;

// Whether any number of the value has a symbol in it.
bool has_symbol(const Value& v) {
  return std::visit(
      [](const auto& x) -> bool {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Number>) return x.is_symbolic();
        else if constexpr (std::is_same_v<T, Vector3> || std::is_same_v<T, lang::Matrix>) {
          for (Eigen::Index i = 0; i < x.size(); ++i)
            if (x(i).is_symbolic()) return true;
          return false;
        } else if constexpr (std::is_same_v<T, Quaternion> || std::is_same_v<T, DualQuaternion>) {
          for (const Number& n : x.components())
            if (n.is_symbolic()) return true;
          return false;
        } else if constexpr (std::is_same_v<T, lang::Record>) {
          for (const lang::Field& f : x.fields)
            if (has_symbol(f.value)) return true;
          return false;
        } else if constexpr (std::is_same_v<T, lang::Degrees>) {
          return has_symbol(lang::decay(x));
        } else {
          return false;
        }
      },
      v);
}

std::size_t width(const std::string& s) { return diag::display_width(s); }

// A tuple of symbolic components longer than this is written one component a line.
constexpr std::size_t k_wrap_width = 80;

class ValueWriter {
 public:
  explicit ValueWriter(const Style& style) : style_(style) {}

  std::string value(const Value& v) {
    switch (lang::kind_of(v)) {
      case Kind::scalar: return scalar(std::get<Number>(v));
      case Kind::vector: {
        const Vector3& x = std::get<Vector3>(v);
        return vector(x);
      }
      case Kind::quaternion: return quaternion(std::get<Quaternion>(v));
      case Kind::dual_quaternion: return dual_quaternion(std::get<DualQuaternion>(v));
      case Kind::matrix: return matrix(std::get<lang::Matrix>(v));
      case Kind::text:
        if (style_.flavour == Flavour::latex) return "\\text{" + latex_text(std::get<lang::Text>(v).text) + "}";
        return "\"" + std::get<lang::Text>(v).text + "\"";
      case Kind::degrees: {
        const auto& angle = std::get<lang::Degrees>(v).angle;
        if (const Number* x = std::get_if<Number>(&angle)) return degrees(*x);
        const Vector3& x = std::get<Vector3>(angle);
        return open() + degrees(x(0)) + ", " + degrees(x(1)) + ", " + degrees(x(2)) + close();
      }
      case Kind::boolean: {
        const char* word = std::get<lang::Boolean>(v).value ? "true" : "false";
        return style_.flavour == Flavour::latex ? std::string("\\text{") + word + "}" : std::string(word);
      }
      case Kind::record: {
        // (axis: (0, 0, 1), angle: π/2, …): each field written as a value of its own
        std::string fields;
        for (const lang::Field& f : std::get<lang::Record>(v).fields)
          fields += (fields.empty() ? "" : ", ") + field_name(f.name) + value(f.value);
        return open() + fields + close();
      }
    }
    return {};
  }

 private:
  // Whether a component is left out (sum notation) or a vector written 0: exactly zero, or a
  // ball around zero (q x q⁻¹ in balls leaves ≈0 where 0 belongs). A ball prints the digits it
  // guarantees, so a small but certain component is never written as 0.
  static bool is_zero(const Number& x) { return x.is_zero(); }

  number::Form form(const Number& x) const { return x.form(style_.digits, style_.rationalize); }
  // The components of one tuple, written alike (number::forms_alike).
  std::vector<number::Form> forms(std::vector<const Number*> xs) const {
    return number::forms_alike(xs, style_.digits, style_.rationalize);
  }

  std::string text(const number::Form& f) const {
    return format_scalar(f, ScalarStyle{style_.flavour, style_.mark_approximate});
  }
  std::string scalar(const Number& x) const { return text(form(x)); }

  // A record's field name and its colon: upright text in LaTeX, not a product of italic variables
  // and a relation (a colon in math is spaced as one).
  std::string field_name(const std::string& name) const {
    return style_.flavour == Flavour::latex ? "\\text{" + latex_text(name) + ": }" : name + ": ";
  }

  // Text inside \text{…}: LaTeX's special characters escaped.
  static std::string latex_text(std::string_view text) {
    std::string out;
    for (char c : text) {
      switch (c) {
        case '\\': out += "\\textbackslash{}"; break;
        case '~': out += "\\textasciitilde{}"; break;
        case '^': out += "\\textasciicircum{}"; break;
        case '#': case '$': case '%': case '&': case '_': case '{': case '}':
          out += '\\';
          out += c;
          break;
        default: out += c;
      }
    }
    return out;
  }

  // An angle x in radians as x/(π/180) degrees: 30°, -45°, and (45/2)° where the number is more than
  // a signed integer or decimal, so that the text reads back as the same angle.
  std::string degrees(const Number& x) const {
    number::Form f =
        (x / (Number::pi(x.context()) / Number::integer(x.context(), 180))).form(style_.digits, style_.rationalize);
    const number::Form& body = f.kind == number::Form::Kind::neg ? f.args[0] : f;
    bool simple = body.kind == number::Form::Kind::integer || body.kind == number::Form::Kind::decimal;
    std::string written = text(f);
    if (!simple) written = open() + written + close();
    const char* mark = style_.flavour == Flavour::ascii ? "deg" : style_.flavour == Flavour::latex ? "^\\circ" : "°";
    return written + mark;
  }

  std::string open() const { return style_.flavour == Flavour::latex ? "\\left(" : "("; }
  std::string close() const { return style_.flavour == Flavour::latex ? "\\right)" : ")"; }

  // The vector in the names of vector symbols, x + T for (x₁ + T₁, x₂ + T₂, x₃ + T₃), if it is one.
  std::optional<std::string> named(const Vector3& x) const {
    auto f = number::vector_form(x(0), x(1), x(2), style_.digits, style_.rationalize);
    if (!f) return std::nullopt;
    return text(*f);
  }

  std::string vector(const Vector3& x) const {
    if (auto n = named(x)) return *n;
    auto f = forms({&x(0), &x(1), &x(2)});
    std::string line = triple(f, 0);
    if (!wraps(line)) return line;
    return tall_triple(f, 0, 1);
  }
  // LaTeX is measured in its source, about twice the width it sets in (\left( is one glyph)
  bool wraps(const std::string& line) const {
    return style_.wrap && width(line) > (style_.flavour == Flavour::latex ? 2 * k_wrap_width : k_wrap_width);
  }
  // (x,\n y,\n z) with the components under each other, `indent` columns in
  std::string tall_triple(const std::vector<number::Form>& f, std::size_t i, std::size_t indent) const {
    std::string pad = ",\n" + std::string(indent, ' ');
    return open() + text(f[i]) + pad + text(f[i + 1]) + pad + text(f[i + 2]) + close();
  }
  // (f[i], f[i+1], f[i+2])
  std::string triple(const std::vector<number::Form>& f, std::size_t i) const {
    return open() + text(f[i]) + ", " + text(f[i + 1]) + ", " + text(f[i + 2]) + close();
  }
  std::vector<number::Form> forms(const Quaternion& q) const {
    const Vector3& v = q.vector();
    return forms({&q.scalar(), &v(0), &v(1), &v(2)});
  }

  // A matrix's entry in LaTeX: its fractions at full size (\dfrac), not shrunk to a script's.
  static std::string displayed_fractions(std::string cell) {
    for (std::size_t p = 0; (p = cell.find("\\frac{", p)) != std::string::npos; p += 7) cell.replace(p, 5, "\\dfrac");
    return cell;
  }

  // By rows, one a line, as it is typed: [[a, b, c],\n [d, e, f],\n [g, h, i]]; LaTeX as a pmatrix.
  std::string matrix(const lang::Matrix& m) {
    bool latex = style_.flavour == Flavour::latex;
    std::string out = latex ? "\\begin{pmatrix}" : "[";
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      if (r > 0) out += latex ? " \\\\[3pt] " : ",\n ";
      if (!latex) out += "[";
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        if (c > 0) out += latex ? " & " : ", ";
        out += latex ? displayed_fractions(scalar(m(r, c))) : scalar(m(r, c));
      }
      if (!latex) out += "]";
    }
    return out + (latex ? "\\end{pmatrix}" : "]");
  }

  std::string quaternion(const Quaternion& q) {
    if (style_.notation == Notation::sum) return sum(q);
    auto f = forms(q);
    if (style_.order == lang::Order::xyzw) {
      // scalar-last, flat as ROS and SciPy write it: (x, y, z, w)
      return open() + text(f[1]) + ", " + text(f[2]) + ", " + text(f[3]) + ", " + text(f[0]) + close();
    }
    if (auto n = named(q.vector())) return open() + text(f[0]) + ", " + *n + close();
    std::string line = open() + text(f[0]) + ", " + triple(f, 1) + close();
    if (!wraps(line)) return line;
    return open() + text(f[0]) + ",\n " + tall_triple(f, 1, 2) + close();
  }

  std::string dual_quaternion(const DualQuaternion& d) {
    const Vector3 &v = d.real().vector(), &w = d.dual().vector();
    if (style_.notation == Notation::sum) {
      bool real_zero = quaternion_zero(d.real()), dual_zero = quaternion_zero(d.dual());
      std::string eps = style_.flavour == Flavour::ascii   ? "eps"
                        : style_.flavour == Flavour::latex ? "\\varepsilon"
                                                           : "ε";
      std::string mul = style_.flavour == Flavour::latex ? " " : "*";
      std::string dual_part = eps + mul + open() + sum(d.dual()) + close();
      if (dual_zero) return sum(d.real());
      if (real_zero) return dual_part;
      return sum(d.real()) + " + " + dual_part;
    }
    // A zero vector is written 0, as the document writes the point (1, 0, 0, x) — but not both
    // at once: (a, 0, aε, 0) would read back as the quaternion (w, x, y, z).
    bool both_zero = vector_zero(v) && vector_zero(w);
    auto fr = forms(d.real()), fd = forms(d.dual());
    auto slot = [&](const Vector3& x, const std::vector<number::Form>& f, bool first) {
      if (auto n = named(x)) return *n;
      return vector_zero(x) && !(both_zero && first) ? std::string("0") : triple(f, 1);
    };
    std::string line =
        open() + text(fr[0]) + ", " + slot(v, fr, true) + ", " + text(fd[0]) + ", " + slot(w, fd, false) + close();
    if (!wraps(line)) return line;
    auto tall = [&](const Vector3& x, const std::vector<number::Form>& f, bool first) {
      if (auto n = named(x)) return *n;
      return vector_zero(x) && !(both_zero && first) ? std::string("0") : tall_triple(f, 1, 2);
    };
    return open() + text(fr[0]) + ",\n " + tall(v, fr, true) + ",\n " + text(fd[0]) + ",\n " + tall(w, fd, false) +
           close();
  }

  bool vector_zero(const Vector3& x) const {
    return is_zero(x(0)) && is_zero(x(1)) && is_zero(x(2));
  }
  bool quaternion_zero(const Quaternion& q) const {
    return is_zero(q.scalar()) && vector_zero(q.vector());
  }

  // a + x i + y j + z k: zero terms left out, a unit coefficient not written, a negative one
  // joined with " - "; 0 when every term is zero.
  std::string sum(const Quaternion& q) const {
    static const char* units[] = {"", "i", "j", "k"};
    auto c = q.components();
    auto all = forms(q);
    std::string out;
    // LaTeX marks a rounded sum once, in front, not each coefficient inside it
    const bool mark_once = style_.flavour == Flavour::latex && style_.mark_approximate;
    const ScalarStyle term_style{style_.flavour, style_.mark_approximate && !mark_once};
    bool any_approximate = false;
    for (int n = 0; n < 4; ++n) {
      if (is_zero(c[n])) continue;
      number::Form f = all[static_cast<std::size_t>(n)];
      any_approximate = any_approximate || rounded(f);
      bool negative = f.is_negative();
      if (negative) f = negated(std::move(f));
      std::string term;
      bool unit_coefficient = f.kind == number::Form::Kind::integer && f.text == "1";
      if (n == 0) {
        term = format_scalar(f, term_style);
      } else if (unit_coefficient) {
        term = units[n];
      } else {
        std::string coefficient = format_scalar(f, term_style);
        // a coefficient that is itself a sum needs parentheses to stay one factor; so does a
        // symbolic quotient ((v₁/2) i), and a symbolic coefficient is set apart by a space (2a i)
        const bool symbolic = c[n].is_symbolic();
        if (f.kind == number::Form::Kind::add || (symbolic && f.kind == number::Form::Kind::div))
          coefficient = open() + coefficient + close();
        // "1/√2 i" reads back by implicit multiplication after a number; "π i" would not
        bool ends_in_digit = !coefficient.empty() && std::isdigit(static_cast<unsigned char>(coefficient.back()));
        const char* times = style_.flavour == Flavour::ascii   ? "*"
                            : style_.flavour == Flavour::latex ? " "
                            : ends_in_digit || symbolic        ? " "
                                                               : "·";
        term = coefficient + times + units[n];
      }
      if (out.empty())
        out = (negative ? "-" : "") + term;
      else
        out += (negative ? " - " : " + ") + term;
    }
    if (out.empty()) return "0";
    return mark_once && any_approximate ? "\\approx " + out : out;
  }

  static bool rounded(const number::Form& f) {
    if (f.approximate) return true;
    for (const number::Form& a : f.args)
      if (rounded(a)) return true;
    return false;
  }

  static number::Form negated(number::Form f) {
    if (f.kind == number::Form::Kind::neg) return std::move(f.args[0]);
    f.text.erase(0, 1);  // a negative decimal
    return f;
  }

  const Style& style_;
};

// A double with 17 significant digits; an exact value too large for a double is null (JSON
// has no infinity).
std::string json_number(const Number& x) {
  double d = x.to_double();
  if (!std::isfinite(d)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

// A quaternion's components (of a dual quaternion, its two parts') in the order asked for.
std::vector<const Number*> ordered_components(const Quaternion& q, lang::Order order) {
  const Vector3& v = q.vector();
  if (order == lang::Order::xyzw) return {&v(0), &v(1), &v(2), &q.scalar()};
  return {&q.scalar(), &v(0), &v(1), &v(2)};
}
std::vector<const Number*> ordered_components(const DualQuaternion& d, lang::Order order) {
  std::vector<const Number*> out = ordered_components(d.real(), order), dual = ordered_components(d.dual(), order);
  out.insert(out.end(), dual.begin(), dual.end());
  return out;
}

// Every number of a value, in the order of its JSON "value" (a record's fields in turn).
void numbers_of(const Value& value, lang::Order order, std::vector<const Number*>& out) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Number>) {
          out.push_back(&x);
        } else if constexpr (std::is_same_v<T, Vector3> || std::is_same_v<T, lang::Matrix>) {
          // a matrix by rows
          if constexpr (std::is_same_v<T, lang::Matrix>) {
            for (Eigen::Index r = 0; r < x.rows(); ++r)
              for (Eigen::Index c = 0; c < x.cols(); ++c) out.push_back(&x(r, c));
          } else {
            for (int i = 0; i < 3; ++i) out.push_back(&x(i));
          }
        } else if constexpr (std::is_same_v<T, Quaternion> || std::is_same_v<T, DualQuaternion>) {
          for (const Number* n : ordered_components(x, order)) out.push_back(n);
        } else if constexpr (std::is_same_v<T, lang::Record>) {
          for (const lang::Field& f : x.fields) numbers_of(f.value, order, out);
        }
      },
      value);
}

const char* json_type(Kind k) {
  switch (k) {
    case Kind::scalar: return "scalar";
    case Kind::vector: return "vector";
    case Kind::quaternion: return "quaternion";
    case Kind::dual_quaternion: return "dualquat";
    case Kind::matrix: return "matrix";
    case Kind::text: return "string";
    case Kind::record: return "record";
    case Kind::boolean: return "boolean";
    case Kind::degrees: break;  // the type of the angle inside
  }
  return "";
}

}  // namespace

Style style_for(const lang::Settings& settings) {
  Style s;
  const bool machine = settings.format == lang::OutputFormat::json || settings.format == lang::OutputFormat::csv;
  s.flavour = machine ? Flavour::unicode : settings.format;
  s.notation = settings.notation;
  s.digits = settings.digits;
  s.rationalize = settings.rationalize;
  s.mark_approximate = !settings.approximate;
  s.order = settings.order;
  s.wrap = settings.wrap;
  return s;
}

namespace {

// A LaTeX value the writer broke into lines (a long tuple, one component a line): one aligned
// block, a row a line, its indent a kern. A bracket \left( … \right) cannot span rows, so one
// whose partner is on another line is written \bigl( … \bigr).
std::string latex_lines(const std::string& text) {
  std::string out = "\\begin{aligned}";
  std::size_t from = 0;
  for (int row = 0; from <= text.size(); ++row) {
    std::size_t end = std::min(text.find('\n', from), text.size());
    std::string line = text.substr(from, end - from);
    from = end + 1;
    std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
    line.erase(0, indent);
    std::vector<std::size_t> open;  // the \left( not closed on this line yet
    for (std::size_t p = 0; p < line.size(); ++p) {
      if (line.compare(p, 6, "\\left(") == 0) {
        open.push_back(p);
      } else if (line.compare(p, 7, "\\right)") == 0) {
        if (!open.empty()) open.pop_back();
        else line.replace(p, 7, "\\bigr)");
      }
    }
    for (auto p = open.rbegin(); p != open.rend(); ++p) line.replace(*p, 6, "\\bigl(");
    out += row > 0 ? " \\\\ &" : "&";
    if (indent > 0) out += "\\kern" + std::to_string(indent / 2) + (indent % 2 ? ".5em " : "em ");
    out += line;
  }
  return out + "\\end{aligned}";
}

}  // namespace

std::string format_value(const lang::Value& value, const Style& style) {
  std::string text = ValueWriter(style).value(value);
  if (style.flavour == Flavour::latex && text.find('\n') != std::string::npos) return latex_lines(text);
  return text;
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string format_json(const lang::Value& value, const Style& style) {
  Style text_style = style;
  text_style.flavour = Flavour::unicode;
  text_style.wrap = false;
  std::string numbers;
  const bool symbolic = has_symbol(value);
  if (!symbolic) std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Number>) {
          numbers = json_number(x);
        } else {
          std::string items;
          auto add = [&](const Number& n) { items += (items.empty() ? "" : ", ") + json_number(n); };
          if constexpr (std::is_same_v<T, Vector3>) {
            for (int i = 0; i < 3; ++i) add(x(i));
            numbers = "[" + items + "]";
          } else if constexpr (std::is_same_v<T, lang::Matrix>) {
            for (Eigen::Index r = 0; r < x.rows(); ++r) {
              std::string row;
              for (Eigen::Index c = 0; c < x.cols(); ++c) row += (c ? ", " : "") + json_number(x(r, c));
              items += (r ? ", [" : "[") + row + "]";
            }
            numbers = "[" + items + "]";
          } else if constexpr (std::is_same_v<T, lang::Text>) {
            numbers = json_string(x.text);
          } else if constexpr (std::is_same_v<T, lang::Boolean>) {
            numbers = x.value ? "true" : "false";
          } else if constexpr (std::is_same_v<T, lang::Degrees>) {
            // the numbers stay radians; "text" shows degrees
            std::string inner = format_json(lang::decay(x), style);
            numbers = inner.substr(inner.find("\"value\": ") + 9);
            numbers.pop_back();
          } else if constexpr (std::is_same_v<T, lang::Record>) {
            // {"axis": {…the field's own object…}, …}
            for (const lang::Field& f : x.fields)
              items += (items.empty() ? "" : ", ") + json_string(f.name) + ": " + format_json(f.value, style);
            numbers = "{" + items + "}";
          } else {
            for (const auto& n : ordered_components(x, style.order)) add(*n);
            numbers = "[" + items + "]";
          }
        }
      },
      value);
  if (symbolic) numbers = "null";
  // "exact": the text is the exact value, not a decimal standing for it (an exact value with no
  // closed form prints as a ≈ decimal; in exact mode every approximate value is marked ≈)
  std::string text = format_value(value, text_style);
  bool exact = lang::is_exact(value) && text.find("≈") == std::string::npos;
  return std::string("{\"type\": \"") + json_type(lang::kind_of(lang::decay(value))) + "\", \"text\": " +
         json_string(text) + ", \"exact\": " + (exact ? "true" : "false") +
         (symbolic ? ", \"symbolic\": true" : "") + ", \"value\": " + numbers + "}";
}

std::string format_json(const lang::Value& value, const Style& style, long index) {
  std::string obj = format_json(value, style);
  obj.pop_back();
  if (!lang::is_exact(value) && !has_symbol(value)) {
    // every digit each ball guarantees: its working precision's digits, cut to the correct ones
    const Value plain = lang::decay(value);
    std::vector<const Number*> numbers;
    numbers_of(plain, style.order, numbers);
    std::string digits;
    for (const Number* n : numbers) {
      const int all = static_cast<int>(static_cast<double>(n->context().precision()) * 0.30103) + 1;
      digits += (digits.empty() ? "" : ", ") + json_string(n->decimal(all));
    }
    obj += ", \"digits\": " + (numbers.size() == 1 ? digits : "[" + digits + "]");
  }
  return obj + ", \"index\": " + std::to_string(index) + "}";
}

namespace {

std::vector<std::string> component_names(const Value& value, lang::Order order, const std::string& prefix) {
  const bool last = order == lang::Order::xyzw;
  const std::vector<std::string> quaternion = last ? std::vector<std::string>{"x", "y", "z", "w"}
                                                   : std::vector<std::string>{"w", "x", "y", "z"};
  std::vector<std::string> names;
  switch (lang::kind_of(value)) {
    case Kind::vector: names = {"x", "y", "z"}; break;
    case Kind::quaternion: names = quaternion; break;
    case Kind::dual_quaternion:
      names = quaternion;
      for (const std::string& n : quaternion) names.push_back("e" + n);  // the dual part, ε's
      break;
    case Kind::matrix: {
      const auto& m = std::get<lang::Matrix>(value);
      for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) names.push_back("m" + std::to_string(r) + std::to_string(c));
      break;
    }
    case Kind::record:
      for (const lang::Field& f : std::get<lang::Record>(value).fields) {
        std::vector<std::string> inner = component_names(f.value, order, f.name);
        names.insert(names.end(), inner.begin(), inner.end());
      }
      return names;
    default: return {prefix.empty() ? "value" : prefix};
  }
  if (!prefix.empty())
    for (std::string& n : names) n = prefix + "." + n;
  return names;
}

}  // namespace

CsvRow format_csv(const lang::Value& value_in, const Style& style) {
  Value value = lang::decay(value_in);
  CsvRow row;
  if (lang::kind_of(value) == Kind::dual_quaternion && style.order == lang::Order::xyzw) {
    // a pose as ROS holds one: the translation, then the unit rotation scalar-last
    const DualQuaternion& d = std::get<DualQuaternion>(value);
    const algebra::Matrix4 m = algebra::homogeneous_matrix(d);
    Quaternion q = d.real().normalized();
    const Vector3& v = q.vector();
    row.names = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    for (const Number* n :
         std::initializer_list<const Number*>{&m(0, 3), &m(1, 3), &m(2, 3), &v(0), &v(1), &v(2), &q.scalar()})
      row.cells.push_back(json_number(*n));
    return row;
  }
  row.names = component_names(value, style.order, "");
  switch (lang::kind_of(value)) {
    case Kind::text: row.cells.push_back(std::get<lang::Text>(value).text); break;
    case Kind::boolean: row.cells.push_back(std::get<lang::Boolean>(value).value ? "true" : "false"); break;
    default: {
      std::vector<const Number*> numbers;
      numbers_of(value, style.order, numbers);
      for (const Number* n : numbers)
        row.cells.push_back(n->is_symbolic() ? format_value(*n, style) : json_number(*n));
    }
  }
  // a cell with a comma or a quote is quoted, as RFC 4180 says
  for (std::string& c : row.cells)
    if (c.find_first_of(",\"\n") != std::string::npos) {
      std::string quoted = "\"";
      for (char ch : c) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      c = quoted + "\"";
    }
  return row;
}

std::string format_json_diagnostic(std::string_view severity, std::string_view message, std::string_view source,
                                   int line, int column) {
  return std::string("{").append(json_string(severity)) + ": " + json_string(message) +
         ", \"source\": " + json_string(source) + ", \"line\": " + std::to_string(line) +
         ", \"column\": " + std::to_string(column) + "}";
}

}  // namespace qc::print
