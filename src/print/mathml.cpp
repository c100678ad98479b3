// The MathML writer of mathml.hpp.
#include "print/mathml.hpp"

#include <cctype>

namespace qc::print {

namespace {

using lang::DualQuaternion;
using lang::Kind;
using lang::Quaternion;
using lang::Value;
using lang::Vector3;
using number::Form;
using number::Number;

// Text as XML content.
std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

std::string mo(std::string_view op) { return "<mo>" + escaped(op) + "</mo>"; }
std::string mrow(const std::string& inner) { return "<mrow>" + inner + "</mrow>"; }
std::string fenced(const std::string& inner) { return mrow(mo("(") + inner + mo(")")); }

// Binding strength as in the text printer (scalar.cpp): a sum loosest, an atom tightest.
enum Level { level_sum = 1, level_product = 2, level_unary = 3, level_power = 4, level_atom = 5 };
Level level_of(const Form& f) {
  switch (f.kind) {
    case Form::Kind::add: return level_sum;
    case Form::Kind::mul: return level_product;
    case Form::Kind::div: return level_atom;  // an <mfrac> is one box
    case Form::Kind::neg: return level_unary;
    case Form::Kind::decimal: return f.is_negative() ? level_unary : level_atom;
    case Form::Kind::pow: return level_power;
    default: return level_atom;
  }
}

constexpr char k_break = '\x1f';
constexpr const char* k_math = "<math xmlns=\"http://www.w3.org/1998/Math/MathML\"";

class Writer {
 public:
  Writer(const Style& style, bool breaks) : style_(style), breaks_(breaks) {}

  std::string form(const Form& f) {
    switch (f.kind) {
      case Form::Kind::integer: return "<mn>" + f.text + "</mn>";
      case Form::Kind::decimal: {
        std::string digits = f.text, out;
        if (f.approximate && style_.mark_approximate) out += mo("≈");
        if (!digits.empty() && digits[0] == '-') {
          out += mo("−");
          digits.erase(0, 1);
        }
        return mrow(out + "<mn>" + digits + "</mn>");
      }
      case Form::Kind::pi: return "<mi>π</mi>";
      case Form::Kind::symbol:  // θ, or v₁ with its subscript below
        if (f.args.empty()) return "<mi>" + escaped(f.text) + "</mi>";
        return "<msub><mi>" + escaped(f.text) + "</mi>" + rigid(f.args[0]) + "</msub>";
      case Form::Kind::neg: return mrow(mo("−") + wrap(f.args[0], level_product));
      case Form::Kind::add: {
        std::string out = form(f.args[0]);
        for (std::size_t i = 1; i < f.args.size(); ++i) {
          const Form& t = f.args[i];
          out += t.kind == Form::Kind::neg ? brk() + mo("−") + wrap(t.args[0], level_product)
                                           : brk() + mo("+") + wrap(t, level_product);
        }
        return mrow(out);
      }
      case Form::Kind::mul: {
        std::string out;
        for (std::size_t i = 0; i < f.args.size(); ++i) {
          if (i > 0) out += f.args[i].kind == Form::Kind::integer ? mo("·") : mo("\u2062");  // invisible times
          out += wrap(f.args[i], level_power);
        }
        return mrow(out);
      }
      case Form::Kind::div: return "<mfrac>" + rigid(f.args[0]) + rigid(f.args[1]) + "</mfrac>";
      case Form::Kind::sqrt: return "<msqrt>" + rigid(f.args[0]) + "</msqrt>";
      case Form::Kind::root: return "<mroot>" + rigid(f.args[0]) + "<mn>" + f.text + "</mn></mroot>";
      case Form::Kind::pow: {
        ++rigid_;
        std::string out = "<msup>" + wrap(f.args[0], level_atom) + form(f.args[1]) + "</msup>";
        --rigid_;
        return out;
      }
      case Form::Kind::cos:
      case Form::Kind::sin:
        return mrow(std::string("<mi>") + (f.kind == Form::Kind::cos ? "cos" : "sin") + "</mi>" + mo("\u2061") +
                    fenced(form(f.args[0])));
    }
    return {};
  }

  std::string value(const Value& v) {
    switch (lang::kind_of(v)) {
      case Kind::scalar: return scalar(std::get<Number>(v));
      case Kind::vector: {
        const Vector3& x = std::get<Vector3>(v);
        return tuple(forms({&x(0), &x(1), &x(2)}), 0, 3);
      }
      case Kind::quaternion: return quaternion(std::get<Quaternion>(v));
      case Kind::dual_quaternion: return dual(std::get<DualQuaternion>(v));
      case Kind::matrix: {
        const lang::Matrix& m = std::get<lang::Matrix>(v);
        std::string rows;
        ++rigid_;
        for (Eigen::Index r = 0; r < m.rows(); ++r) {
          rows += "<mtr>";
          for (Eigen::Index c = 0; c < m.cols(); ++c) rows += "<mtd>" + scalar(m(r, c)) + "</mtd>";
          rows += "</mtr>";
        }
        --rigid_;
        return mrow(mo("[") + "<mtable>" + rows + "</mtable>" + mo("]"));
      }
      case Kind::text: return "<mtext>\"" + escaped(std::get<lang::Text>(v).text) + "\"</mtext>";
      case Kind::boolean:
        return std::string("<mtext>") + (std::get<lang::Boolean>(v).value ? "true" : "false") + "</mtext>";
      case Kind::record: {
        std::string fields;
        for (const lang::Field& f : std::get<lang::Record>(v).fields)
          fields += (fields.empty() ? "" : mo(",") + brk()) + "<mtext>" + escaped(f.name) + "</mtext>" + mo(":") +
                    value(f.value);
        return fenced(fields);
      }
      case Kind::degrees: {
        // as the text printer writes it, 30° or (30°, 45°, 60°): the degrees are its arithmetic
        Style text = style_;
        text.flavour = Flavour::unicode;
        return "<mtext>" + escaped(format_value(v, text)) + "</mtext>";
      }
    }
    return {};
  }

 private:
  // A place the line may break, where every box around it is a row (not inside a fraction, a
  // root, a script or a table): the mark format_mathml_lines cuts at.
  std::string brk() const { return breaks_ && rigid_ == 0 ? std::string(1, k_break) : std::string(); }
  std::string rigid(const Form& f) {
    ++rigid_;
    std::string s = form(f);
    --rigid_;
    return s;
  }
  std::string wrap(const Form& f, Level min) {
    std::string s = form(f);
    return level_of(f) < min ? fenced(s) : s;
  }
  std::string scalar(const Number& x) { return form(x.form(style_.digits, style_.rationalize)); }
  std::vector<Form> forms(std::vector<const Number*> xs) const {
    return number::forms_alike(xs, style_.digits, style_.rationalize);
  }
  std::string tuple(const std::vector<Form>& f, std::size_t from, std::size_t n) {
    std::string inner;
    for (std::size_t i = from; i < from + n; ++i) inner += (i > from ? mo(",") + brk() : "") + form(f[i]);
    return fenced(inner);
  }
  std::vector<Form> forms(const Quaternion& q) const {
    const Vector3& v = q.vector();
    return forms({&q.scalar(), &v(0), &v(1), &v(2)});
  }
  static bool zero(const Vector3& v) { return v(0).is_zero() && v(1).is_zero() && v(2).is_zero(); }

  std::string quaternion(const Quaternion& q) {
    if (style_.notation == Notation::sum) return sum(q);
    auto f = forms(q);
    return fenced(form(f[0]) + mo(",") + brk() + tuple(f, 1, 3));
  }

  // a + x i + y j + z k, zero terms left out and unit coefficients not written, as the text printer
  std::string sum(const Quaternion& q) {
    static const char* units[] = {"", "i", "j", "k"};
    auto c = q.components();
    auto f = forms(q);
    std::string out;
    for (std::size_t n = 0; n < 4; ++n) {
      if (c[n].is_zero()) continue;
      Form t = f[n];
      bool negative = t.is_negative();
      if (negative) {
        if (t.kind == Form::Kind::neg) t = Form(t.args[0]);
        else t.text.erase(0, 1);
      }
      std::string term;
      bool one = t.kind == Form::Kind::integer && t.text == "1";
      if (n == 0) term = form(t);
      else if (one) term = std::string("<mi>") + units[n] + "</mi>";
      else term = mrow(wrap(t, level_product) + mo("\u2062") + "<mi>" + units[n] + "</mi>");
      out += out.empty() ? (negative ? mo("−") : "") + term : brk() + mo(negative ? "−" : "+") + term;
    }
    return out.empty() ? "<mn>0</mn>" : mrow(out);
  }

  std::string dual(const DualQuaternion& d) {
    if (style_.notation == Notation::sum) {
      bool real_zero = d.real().scalar().is_zero() && zero(d.real().vector());
      bool dual_zero = d.dual().scalar().is_zero() && zero(d.dual().vector());
      std::string eps = mrow("<mi>ε</mi>" + mo("\u2062") + fenced(sum(d.dual())));
      if (dual_zero) return sum(d.real());
      if (real_zero) return eps;
      return mrow(sum(d.real()) + brk() + mo("+") + eps);
    }
    const Vector3 &v = d.real().vector(), &w = d.dual().vector();
    bool both = zero(v) && zero(w);
    auto fr = forms(d.real()), fd = forms(d.dual());
    auto slot = [&](const Vector3& x, const std::vector<Form>& f, bool first) {
      return zero(x) && !(both && first) ? std::string("<mn>0</mn>") : tuple(f, 1, 3);
    };
    return fenced(form(fr[0]) + mo(",") + brk() + slot(v, fr, true) + mo(",") + brk() + form(fd[0]) + mo(",") +
                  brk() + slot(w, fd, false));
  }

  const Style& style_;
  bool breaks_;
  int rigid_ = 0;
};

}  // namespace

std::string format_mathml(const lang::Value& value, const Style& style) {
  return std::string(k_math) + " display=\"block\">" + Writer(style, false).value(value) + "</math>";
}

std::vector<std::string> format_mathml_lines(const lang::Value& value, const Style& style) {
  const std::string marked = Writer(style, true).value(value);
  std::vector<std::string> pieces;
  std::vector<std::string> open;  // the rows open where the piece ends, outermost first
  std::string piece;
  auto begin_piece = [&] {
    piece = std::string(k_math) + " display=\"inline\">";
    for (const std::string& tag : open) piece += tag;
  };
  auto end_piece = [&] {
    for (auto tag = open.rbegin(); tag != open.rend(); ++tag)
      piece += "</" + tag->substr(1, tag->find_first_of(" >") - 1) + ">";
    pieces.push_back(piece + "</math>");
  };
  begin_piece();
  for (std::size_t i = 0; i < marked.size();) {
    if (marked[i] == k_break) {
      end_piece();
      begin_piece();
      ++i;
      continue;
    }
    if (marked[i] == '<') {
      std::size_t end = marked.find('>', i);
      std::string tag = marked.substr(i, end - i + 1);
      // an operator at a piece's edge is still infix (as first or last of its row it would be
      // taken as prefix or postfix, and lose its space)
      if (tag == "<mo>") {
        const std::size_t close = marked.find("</mo>", end);
        if ((i > 0 && marked[i - 1] == k_break) || (close + 5 < marked.size() && marked[close + 5] == k_break))
          tag = "<mo form=\"infix\">";
      }
      if (tag[1] == '/') open.pop_back();
      else if (!tag.ends_with("/>")) open.push_back(tag);
      piece += tag;
      i = end + 1;
      continue;
    }
    piece += marked[i++];
  }
  end_piece();
  return pieces;
}

}  // namespace qc::print
