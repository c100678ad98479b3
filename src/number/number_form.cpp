// Number → Form: the canonical way quatcalc writes an exact number.
//
// The order of attempts follows the cost: a rational reads straight off the ca_t; an element of a
// quadratic field Q(√D) reads off its two coordinates (the fast path for the document's 1/√2);
// other algebraic numbers go through qqbar — a quadratic by qqbar_get_quadratic, a higher degree
// by Calcium's formula search for a real radical expression (which we then tidy and check by
// evaluating it back), else the trigonometric form cos(pπ/q) that qqbar_acos_pi recognises; a
// rational multiple of π prints as such; anything left is a decimal marked as rounded.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>

#include <flint/fmpq_poly.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpz_vec.h>

#include "number/calcium_access.hpp"
#include "number/symbolic.hpp"

namespace qc::number {

std::string fmpz_to_string(const fmpz_t z) {
  char* s = fmpz_get_str(nullptr, 10, z);
  std::string out(s);
  flint_free(s);
  return out;
}

namespace {

// Tidies a numeral: trailing zeros of the mantissa go, "e+20" becomes "e20", "e-05" "e-5".
std::string tidy_numeral(std::string s) {
  std::string mantissa = s, exponent;
  if (auto e = s.find_first_of("eE"); e != std::string::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
  }
  if (mantissa.find('.') != std::string::npos) {
    while (!mantissa.empty() && mantissa.back() == '0') mantissa.pop_back();
    if (!mantissa.empty() && mantissa.back() == '.') mantissa.pop_back();
  }
  if (exponent.empty()) return mantissa;
  bool negative = exponent[0] == '-';
  std::size_t start = (exponent[0] == '-' || exponent[0] == '+') ? 1 : 0;
  while (start + 1 < exponent.size() && exponent[start] == '0') ++start;
  // Below a million a decimal is written out, as printf's %g writes 9.96 to six digits: with one
  // or two digits, 9.96 is 10 and π is 3, not 1e1 and 3e0 (the digits are still the ones asked for).
  if (!negative && exponent.size() - start == 1 && exponent[start] < '6') {
    const std::size_t shift = static_cast<std::size_t>(exponent[start] - '0');
    const std::size_t sign = !mantissa.empty() && mantissa[0] == '-' ? 1 : 0;
    std::string digits = mantissa.substr(sign);
    std::size_t point = digits.find('.');
    if (point == std::string::npos) point = digits.size();
    else digits.erase(point, 1);
    point += shift;
    if (digits.size() < point) digits.append(point - digits.size(), '0');
    if (point < digits.size()) digits.insert(point, 1, '.');
    return mantissa.substr(0, sign) + digits;
  }
  return mantissa + "e" + (negative ? "-" : "") + exponent.substr(start);
}

}  // namespace

std::string double_decimal(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), x);
  return tidy_numeral(buf);
}

std::string arb_decimal(const arb_t x, int digits) {
  if (arb_contains_zero(x)) return "0";  // a ball around zero: no digit of it is certain
  char* s = arb_get_str(x, std::max(digits, 1), ARB_STR_NO_RADIUS);
  std::string out(s);
  flint_free(s);
  if (!out.empty() && out[0] == '[') return "0";  // a ball around zero: below every shown digit
  return tidy_numeral(out);
}

namespace {

using Kind = Form::Kind;

Form integer_form(const fmpz_t z) {
  if (fmpz_sgn(z) < 0) {
    Fmpz a;
    fmpz_neg(a.v, z);
    return Form::make(Kind::neg, {Form::integer(fmpz_to_string(a.v))});
  }
  return Form::integer(fmpz_to_string(z));
}

Form negate(Form f) {
  if (f.kind == Kind::neg) return std::move(f.args[0]);
  if (f.is_zero()) return f;
  return Form::make(Kind::neg, {std::move(f)});
}

Form rational_form(const fmpz_t num, const fmpz_t den) {
  if (fmpz_is_one(den)) return integer_form(num);
  Fmpz a;
  fmpz_abs(a.v, num);
  Form f = Form::make(Kind::div, {Form::integer(fmpz_to_string(a.v)), Form::integer(fmpz_to_string(den))});
  return fmpz_sgn(num) < 0 ? negate(std::move(f)) : f;
}

// |b|·√d as a factor list: √d, or 3√d.
Form surd_term(const fmpz_t abs_b, const fmpz_t d) {
  Form root = Form::make(Kind::sqrt, {Form::integer(fmpz_to_string(d))});
  if (fmpz_is_one(abs_b)) return root;
  return Form::make(Kind::mul, {Form::integer(fmpz_to_string(abs_b)), std::move(root)});
}

// (a + b√d)/q with d > 1 squarefree, q > 0, in the document's style.
Form quadratic_form(const fmpz_t a_in, const fmpz_t b_in, const fmpz_t d, const fmpz_t q_in, bool rationalize) {
  Fmpz a, b, q, g;
  fmpz_set(a.v, a_in);
  fmpz_set(b.v, b_in);
  fmpz_set(q.v, q_in);
  fmpz_gcd(g.v, a.v, b.v);
  fmpz_gcd(g.v, g.v, q.v);
  if (!fmpz_is_zero(g.v) && !fmpz_is_one(g.v)) {
    fmpz_divexact(a.v, a.v, g.v);
    fmpz_divexact(b.v, b.v, g.v);
    fmpz_divexact(q.v, q.v, g.v);
  }
  if (fmpz_is_zero(b.v)) return rational_form(a.v, q.v);
  Fmpz abs_b;
  fmpz_abs(abs_b.v, b.v);
  bool b_negative = fmpz_sgn(b.v) < 0;
  if (fmpz_is_zero(a.v)) {
    Form f;
    if (fmpz_is_one(q.v)) {
      f = surd_term(abs_b.v, d);
    } else if (!rationalize && fmpz_is_one(abs_b.v) && fmpz_divisible(q.v, d)) {
      // √d/(k·d) = 1/(k√d): the document writes cos(π/4) as 1/√2.
      Fmpz k;
      fmpz_divexact(k.v, q.v, d);
      f = Form::make(Kind::div, {Form::integer("1"), surd_term(k.v, d)});
    } else {
      f = Form::make(Kind::div, {surd_term(abs_b.v, d), Form::integer(fmpz_to_string(q.v))});
    }
    return b_negative ? negate(std::move(f)) : f;
  }
  // Both terms: over a denominator a common minus sign goes in front, -(1+√5)/4; otherwise the
  // rational term leads unless it is negative and the surd positive (2√2 - 1, not -1 + 2√2).
  bool all_negative = b_negative && fmpz_sgn(a.v) < 0 && !fmpz_is_one(q.v);
  if (all_negative) {
    fmpz_neg(a.v, a.v);
    b_negative = false;
  }
  Form rational = integer_form(a.v);
  Form surd = surd_term(abs_b.v, d);
  if (b_negative) surd = negate(std::move(surd));
  Form sum = (fmpz_sgn(a.v) < 0 && !b_negative) ? Form::make(Kind::add, {std::move(surd), std::move(rational)})
                                                 : Form::make(Kind::add, {std::move(rational), std::move(surd)});
  if (!fmpz_is_one(q.v)) sum = Form::make(Kind::div, {std::move(sum), Form::integer(fmpz_to_string(q.v))});
  return all_negative ? negate(std::move(sum)) : sum;
}

// p·π/q.
Form pi_form(const fmpz_t p, const fmpz_t q) {
  if (fmpz_is_zero(p)) return Form::integer("0");
  Fmpz a;
  fmpz_abs(a.v, p);
  Form f = fmpz_is_one(a.v) ? Form::make(Kind::pi, {})
                            : Form::make(Kind::mul, {Form::integer(fmpz_to_string(a.v)), Form::make(Kind::pi, {})});
  if (!fmpz_is_one(q)) f = Form::make(Kind::div, {std::move(f), Form::integer(fmpz_to_string(q))});
  return fmpz_sgn(p) < 0 ? negate(std::move(f)) : f;
}

// ---- Calcium's formula, as a Form ----

bool integer_value(const Form& f, Fmpz& out) {
  if (f.kind == Kind::integer) return fmpz_set_str(out.v, f.text.c_str(), 10) == 0;
  if (f.kind == Kind::neg && f.args[0].kind == Kind::integer) {
    if (fmpz_set_str(out.v, f.args[0].text.c_str(), 10) != 0) return false;
    fmpz_neg(out.v, out.v);
    return true;
  }
  return false;
}

std::optional<Form> from_fexpr(const fexpr_t e, int depth = 0) {
  if (depth > 64) return std::nullopt;
  if (fexpr_is_integer(e)) {
    Fmpz z;
    fexpr_get_fmpz(z.v, e);
    return integer_form(z.v);
  }
  if (fexpr_is_builtin_symbol(e, FEXPR_Pi)) return Form::make(Kind::pi, {});
  slong n = fexpr_nargs(e);
  std::vector<Form> args;
  for (slong i = 0; i < n; ++i) {
    Fexpr a;
    fexpr_arg(a.v, e, i);
    auto f = from_fexpr(a.v, depth + 1);
    if (!f) return std::nullopt;
    args.push_back(std::move(*f));
  }
  if (fexpr_is_builtin_call(e, FEXPR_Add) && n >= 2) return Form::make(Kind::add, std::move(args));
  if (fexpr_is_builtin_call(e, FEXPR_Sub) && n == 2) {
    args[1] = negate(std::move(args[1]));
    return Form::make(Kind::add, std::move(args));
  }
  if (fexpr_is_builtin_call(e, FEXPR_Neg) && n == 1) return negate(std::move(args[0]));
  if (fexpr_is_builtin_call(e, FEXPR_Mul) && n >= 2) return Form::make(Kind::mul, std::move(args));
  if (fexpr_is_builtin_call(e, FEXPR_Div) && n == 2) return Form::make(Kind::div, std::move(args));
  if (fexpr_is_builtin_call(e, FEXPR_Sqrt) && n == 1) return Form::make(Kind::sqrt, std::move(args));
  if (fexpr_is_builtin_call(e, FEXPR_Pow) && n == 2) {
    Fmpz k;
    if (integer_value(args[1], k)) return Form::make(Kind::pow, std::move(args));
    const Form& ex = args[1];
    if (ex.kind == Kind::div && ex.args[0].kind == Kind::integer && ex.args[0].text == "1" &&
        ex.args[1].kind == Kind::integer) {
      std::string index = ex.args[1].text;
      return Form::make(Kind::root, {std::move(args[0])}, index);
    }
  }
  return std::nullopt;
}

// m · f for a positive integer m, distributing over sums.
Form scale(Form f, const fmpz_t m) {
  if (fmpz_is_one(m)) return f;
  Fmpz z;
  if (integer_value(f, z)) {
    fmpz_mul(z.v, z.v, m);
    return integer_form(z.v);
  }
  switch (f.kind) {
    case Kind::neg: return negate(scale(std::move(f.args[0]), m));
    case Kind::add:
      for (auto& t : f.args) t = scale(std::move(t), m);
      return f;
    case Kind::mul:
      if (integer_value(f.args[0], z)) {
        fmpz_mul(z.v, z.v, m);
        f.args[0] = integer_form(z.v);
        return f;
      }
      f.args.insert(f.args.begin(), Form::integer(fmpz_to_string(m)));
      return f;
    default: return Form::make(Kind::mul, {Form::integer(fmpz_to_string(m)), std::move(f)});
  }
}

// √n for an integer n ≥ 0, with square factors taken out: √12 → 2√3. Only primes of up to
// 32 bits are looked for (fmpz_factor_smooth), with a perfect-square test of what is left:
// a full factorisation of an 80-digit radicand could take minutes. So a radicand with a large
// repeated prime factor may stay unreduced, which is still an equal, correct form.
Form sqrt_of_integer(const fmpz_t n) {
  Fmpz outside, inside, r;
  fmpz_one(outside.v);
  if (fmpz_is_square(n)) {
    fmpz_sqrt(r.v, n);
    return Form::integer(fmpz_to_string(r.v));
  }
  fmpz_factor_t fac;
  fmpz_factor_init(fac);
  bool complete = fmpz_factor_smooth(fac, n, 32, 0) != 0;
  fmpz_one(inside.v);
  for (slong i = 0; i < fac->num; ++i) {
    const fmpz* p = fac->p + i;
    bool cofactor = !complete && i == fac->num - 1;  // possibly composite
    if (cofactor && fac->exp[i] == 1 && fmpz_is_square(p)) {
      fmpz_sqrt(r.v, p);
      fmpz_mul(outside.v, outside.v, r.v);
      continue;
    }
    Fmpz power;
    fmpz_pow_ui(power.v, p, fac->exp[i] / 2);
    fmpz_mul(outside.v, outside.v, power.v);
    if (fac->exp[i] % 2) fmpz_mul(inside.v, inside.v, p);
  }
  fmpz_factor_clear(fac);
  return surd_term(outside.v, inside.v);
}

// Bottom-up tidying of Calcium's formulas into the document's style. Each rule is an identity;
// the caller checks the result against the exact value all the same.
Form tidy(Form f) {
  for (auto& a : f.args) a = tidy(std::move(a));
  Fmpz n, m;
  if (f.kind == Kind::sqrt && integer_value(f.args[0], n) && fmpz_sgn(n.v) >= 0) return sqrt_of_integer(n.v);
  if (f.kind == Kind::sqrt && f.args[0].kind == Kind::div && integer_value(f.args[0].args[1], n) &&
      fmpz_sgn(n.v) > 0) {
    // √(X/k) = √(m·X)/√(m·k) with m the squarefree part of k, so that m·k is a square.
    Form rest = sqrt_of_integer(n.v);  // s√m
    Fmpz s;
    fmpz_one(s.v);
    if (rest.kind == Kind::integer) {
      fmpz_one(m.v);
    } else if (rest.kind == Kind::sqrt) {
      fmpz_set_str(m.v, rest.args[0].text.c_str(), 10);
    } else {
      fmpz_set_str(m.v, rest.args[1].args[0].text.c_str(), 10);
    }
    Fmpz root;
    fmpz_mul(root.v, n.v, m.v);
    fmpz_sqrt(root.v, root.v);
    Form inner = scale(std::move(f.args[0].args[0]), m.v);
    Form numerator = tidy(Form::make(Kind::sqrt, {std::move(inner)}));
    if (fmpz_is_one(root.v)) return numerator;
    return Form::make(Kind::div, {std::move(numerator), Form::integer(fmpz_to_string(root.v))});
  }
  if (f.kind == Kind::mul) {
    // √a·√b → √(ab), then take square factors out again.
    std::vector<Form> others;
    Fmpz radicand, coeff;
    fmpz_one(radicand.v);
    fmpz_one(coeff.v);
    int roots = 0;
    for (auto& a : f.args) {
      if (a.kind == Kind::sqrt && integer_value(a.args[0], n)) {
        fmpz_mul(radicand.v, radicand.v, n.v);
        ++roots;
      } else if (integer_value(a, n)) {
        fmpz_mul(coeff.v, coeff.v, n.v);
      } else {
        others.push_back(std::move(a));
      }
    }
    if (roots >= 2 || (roots == 1 && others.empty())) {
      Form r = sqrt_of_integer(radicand.v);
      std::vector<Form> factors;
      if (r.kind == Kind::mul) {
        fmpz_set_str(n.v, r.args[0].text.c_str(), 10);
        fmpz_mul(coeff.v, coeff.v, n.v);
        Form root = std::move(r.args[1]);  // not r = std::move(r.args[1]): that frees its own source
        r = std::move(root);
      } else if (r.kind == Kind::integer) {
        fmpz_set_str(n.v, r.text.c_str(), 10);
        fmpz_mul(coeff.v, coeff.v, n.v);
        r = Form::integer("1");
      }
      bool negative = fmpz_sgn(coeff.v) < 0;
      fmpz_abs(coeff.v, coeff.v);
      if (!fmpz_is_one(coeff.v)) factors.push_back(Form::integer(fmpz_to_string(coeff.v)));
      if (!(r.kind == Kind::integer && r.text == "1")) factors.push_back(std::move(r));
      for (auto& o : others) factors.push_back(std::move(o));
      Form out = factors.empty() ? Form::integer("1")
                 : factors.size() == 1 ? std::move(factors[0])
                                       : Form::make(Kind::mul, std::move(factors));
      return negative ? negate(std::move(out)) : out;
    }
    // not simplified: the coefficient, the other factors in their order, the square root of an
    // integer, and last a root of a sum (π√2√(2+√2): the grammar reads a factor after a closing
    // parenthesis as a call)
    std::vector<Form> factors, nested;
    if (!fmpz_is_one(coeff.v) || others.empty()) factors.push_back(integer_form(coeff.v));
    for (auto& o : others) {
      bool parenthesised = (o.kind == Kind::sqrt || o.kind == Kind::root) && o.args[0].kind != Kind::integer;
      (parenthesised ? nested : factors).push_back(std::move(o));
    }
    if (roots == 1) factors.push_back(Form::make(Kind::sqrt, {Form::integer(fmpz_to_string(radicand.v))}));
    for (auto& o : nested) factors.push_back(std::move(o));
    return factors.size() == 1 ? std::move(factors[0]) : Form::make(Kind::mul, std::move(factors));
  }
  return f;
}

// Evaluates a Form back into Calcium, to check a tidied formula against the value it stands for.
bool evaluate(ca_t out, const Form& f, ca_ctx_struct* ctx) {
  Fmpz z;
  switch (f.kind) {
    case Kind::integer:
      if (fmpz_set_str(z.v, f.text.c_str(), 10) != 0) return false;
      ca_set_fmpz(out, z.v, ctx);
      return true;
    case Kind::pi: ca_pi(out, ctx); return true;
    case Kind::neg:
      if (!evaluate(out, f.args[0], ctx)) return false;
      ca_neg(out, out, ctx);
      return true;
    case Kind::add:
    case Kind::mul:
    case Kind::div:
    case Kind::pow: {
      if (f.args.empty() || !evaluate(out, f.args[0], ctx)) return false;
      ca_t t;
      ca_init(t, ctx);
      bool ok = true;
      for (std::size_t i = 1; ok && i < f.args.size(); ++i) {
        ok = evaluate(t, f.args[i], ctx);
        if (!ok) break;
        if (f.kind == Kind::add) ca_add(out, out, t, ctx);
        if (f.kind == Kind::mul) ca_mul(out, out, t, ctx);
        if (f.kind == Kind::div) ca_div(out, out, t, ctx);
        if (f.kind == Kind::pow) ca_pow(out, out, t, ctx);
      }
      ca_clear(t, ctx);
      return ok;
    }
    case Kind::sqrt:
      if (!evaluate(out, f.args[0], ctx)) return false;
      ca_sqrt(out, out, ctx);
      return true;
    case Kind::root: {
      if (!evaluate(out, f.args[0], ctx)) return false;
      Fmpq e;
      fmpz_one(fmpq_numref(e.v));
      if (fmpz_set_str(fmpq_denref(e.v), f.text.c_str(), 10) != 0) return false;
      ca_pow_fmpq(out, out, e.v, ctx);
      return true;
    }
    case Kind::cos:
    case Kind::sin:
    case Kind::decimal:
    case Kind::symbol: return false;
  }
  return false;
}

// Whether a written form stands for x: evaluated back in Calcium and compared exactly. Every
// form the printer builds by rules (tidied formulas, polynomials in the generators) is checked so.
bool denotes(const Form& f, const ca_struct* x, ca_ctx_struct* ctx) {
  ca_t back;
  ca_init(back, ctx);
  bool ok = evaluate(back, f, ctx) && ca_check_equal(back, x, ctx) == T_TRUE;
  ca_clear(back, ctx);
  return ok;
}

std::optional<Form> radical_form(const qqbar_t v, const ca_struct* exact, ca_ctx_struct* ctx) {
  Fexpr formula;
  ulong flags = QQBAR_FORMULA_ALL & ~(QQBAR_FORMULA_GAUSSIANS | QQBAR_FORMULA_CYCLOTOMICS);
  if (!qqbar_get_fexpr_formula(formula.v, v, flags)) return std::nullopt;
  auto form = from_fexpr(formula.v);
  if (!form) return std::nullopt;
  Form tidied = tidy(std::move(*form));
  if (!denotes(tidied, exact, ctx)) return std::nullopt;
  return tidied;
}

Form decimal_form(const Number& x, int digits) {
  Form f;
  f.kind = Kind::decimal;
  f.text = x.decimal(digits);
  f.approximate = true;
  return f;
}

// Coordinates (a, b) of x = a + b√D in a quadratic field Q(√D) whose defining polynomial is
// x² − D; false for any other field.
bool quadratic_coordinates(const ca_struct* x, ca_ctx_struct* ctx, Fmpq& a, Fmpq& b, Fmpz& d) {
  if (!ca_is_nf_elem(x, ctx)) return false;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  nf_struct* nf = CA_FIELD_NF(field);
  if (!(nf->flag & NF_QUADRATIC)) return false;
  const fmpq_poly_struct* pol = nf->pol;
  // x² + 0·x + c with c < 0: the generator is √(−c)
  if (fmpq_poly_length(pol) != 3 || !fmpz_is_zero(pol->coeffs + 1) || !fmpz_equal(pol->coeffs + 2, pol->den))
    return false;
  if (fmpz_sgn(pol->coeffs) >= 0) return false;
  if (!fmpz_is_one(pol->den)) return false;
  // The generator must be the positive root.
  if (qqbar_sgn_re(CA_FIELD_NF_QQBAR(field)) <= 0) return false;
  fmpz_neg(d.v, pol->coeffs);
  nf_elem_get_coeff_fmpq(a.v, CA_NF_ELEM(x), 0, nf);
  nf_elem_get_coeff_fmpq(b.v, CA_NF_ELEM(x), 1, nf);
  return true;
}

Form quadratic_from_coordinates(const Fmpq& a, const Fmpq& b, const Fmpz& d, bool rationalize) {
  Fmpz q, an, bn;
  fmpz_lcm(q.v, fmpq_denref(a.v), fmpq_denref(b.v));
  fmpz_divexact(an.v, q.v, fmpq_denref(a.v));
  fmpz_mul(an.v, an.v, fmpq_numref(a.v));
  fmpz_divexact(bn.v, q.v, fmpq_denref(b.v));
  fmpz_mul(bn.v, bn.v, fmpq_numref(b.v));
  // D from Calcium is squarefree for fields it made from √n, but make sure.
  Form root = sqrt_of_integer(d.v);
  if (root.kind == Kind::mul) {
    Fmpz k, dd;
    fmpz_set_str(k.v, root.args[0].text.c_str(), 10);
    fmpz_set_str(dd.v, root.args[1].args[0].text.c_str(), 10);
    fmpz_mul(bn.v, bn.v, k.v);
    return quadratic_form(an.v, bn.v, dd.v, q.v, rationalize);
  }
  return quadratic_form(an.v, bn.v, d.v, q.v, rationalize);
}

// A generator of a Calcium field written as a Form: π, ⁿ√c for a qqbar whose minimal polynomial
// is xⁿ − c with its positive root, or √y for Calcium's square root of a y it can write.
// Anything else has no simple name here.
std::optional<Form> exact_form(const ca_struct* x, ca_ctx_struct* ctx, bool rationalize);
// An approximate count of the characters a form prints as (for choosing the shorter of two).
std::size_t form_width(const Form& f);
// The widest closed form that the sums and nested radicals print: a longer one is not a form a
// reader takes in on one line, and prints as a proven decimal.
constexpr std::size_t k_max_form_width = 80;

// c^(1/n) for an integer c > 1, as √c, ∛c, ∜c…: the real positive root of L·xⁿ − C with C/L = c.
struct BinomialRoot {
  Fmpz radicand;
  slong index = 0;
};

// g, the real positive root of L·xⁿ − C, as ⁿ√c / L with c = C·Lⁿ⁻¹.
bool binomial_root(const qqbar_struct* g, BinomialRoot& out, Fmpz& lead) {
  slong n = qqbar_degree(g);
  const fmpz_poly_struct* pol = QQBAR_POLY(g);
  if (n < 2 || !qqbar_is_real(g) || qqbar_sgn_re(g) <= 0) return false;
  for (slong i = 1; i < n; ++i)
    if (!fmpz_is_zero(pol->coeffs + i)) return false;
  if (fmpz_sgn(pol->coeffs + n) <= 0 || fmpz_sgn(pol->coeffs) >= 0) return false;
  fmpz_set(lead.v, pol->coeffs + n);
  Fmpz t;
  fmpz_pow_ui(t.v, lead.v, static_cast<ulong>(n - 1));
  fmpz_neg(out.radicand.v, pol->coeffs);
  fmpz_mul(out.radicand.v, out.radicand.v, t.v);
  out.index = n;
  return true;
}

// ⁿ√(c^power) with the n-th powers of small primes taken out and the index lowered where the
// radicand is a power itself: ∛16 = 2∛2, ∜4 = √2.
Form root_form(const BinomialRoot& r, ulong power = 1) {
  Fmpz c, outside, pk, t;
  fmpz_pow_ui(c.v, r.radicand.v, power);
  fmpz_one(outside.v);
  slong n = r.index;
  for (ulong p = 2; p < 1000; p = n_nextprime(p, 0)) {
    fmpz_set_ui(pk.v, p);
    fmpz_pow_ui(pk.v, pk.v, static_cast<ulong>(n));
    if (fmpz_cmp(pk.v, c.v) > 0) break;
    while (fmpz_divisible(c.v, pk.v)) {
      fmpz_divexact(c.v, c.v, pk.v);
      fmpz_mul_ui(outside.v, outside.v, p);
    }
  }
  for (slong d = n; d >= 2; --d) {
    if (n % d != 0) continue;
    if (fmpz_root(t.v, c.v, d) && fmpz_cmp_ui(c.v, 1) > 0) {
      fmpz_set(c.v, t.v);
      n /= d;
      break;
    }
  }
  Form root;
  if (fmpz_is_one(c.v) || n == 1) {
    fmpz_mul(outside.v, outside.v, c.v);
    return Form::integer(fmpz_to_string(outside.v));
  }
  Form radicand = Form::integer(fmpz_to_string(c.v));
  root = n == 2 ? Form::make(Kind::sqrt, {std::move(radicand)})
                : Form::make(Kind::root, {std::move(radicand)}, std::to_string(n));
  if (fmpz_is_one(outside.v)) return root;
  return Form::make(Kind::mul, {Form::integer(fmpz_to_string(outside.v)), std::move(root)});
}

std::optional<Form> root_generator_form(const qqbar_struct* g) {
  BinomialRoot r;
  Fmpz lead;
  if (!binomial_root(g, r, lead) || !fmpz_is_one(lead.v)) return std::nullopt;
  return root_form(r);
}

std::optional<Form> generator_form(ca_ext_srcptr ext, ca_ctx_struct* ctx) {
  if (CA_EXT_HEAD(ext) == CA_Pi) return Form::make(Kind::pi, {});
  // √y of a y written exactly itself (the nested radicals of the half angles: √(2+√2))
  if (CA_EXT_HEAD(ext) == CA_Sqrt && CA_EXT_FUNC_NARGS(ext) == 1) {
    auto inner = exact_form(CA_EXT_FUNC_ARGS(ext), ctx, false);
    if (!inner) return std::nullopt;
    return tidy(Form::make(Kind::sqrt, {std::move(*inner)}));
  }
  if (!CA_EXT_IS_QQBAR(ext)) return std::nullopt;
  return root_generator_form(CA_EXT_QQBAR(ext));
}

// A polynomial over the field's generators as a sum of terms c·g1^e1·g2^e2…, constant first.
std::optional<Form> polynomial_form(const fmpz_mpoly_struct* p, const std::vector<Form>& gens,
                                    const fmpz_mpoly_ctx_struct* mctx) {
  slong terms = fmpz_mpoly_length(p, mctx);
  if (terms == 0) return Form::integer("0");
  std::vector<Form> parts;
  std::vector<ulong> exps(gens.size());
  for (slong t = terms - 1; t >= 0; --t) {  // Calcium keeps the highest degree first
    Fmpz c;
    fmpz_mpoly_get_term_coeff_fmpz(c.v, p, t, mctx);
    fmpz_mpoly_get_term_exp_ui(exps.data(), p, t, mctx);
    std::vector<Form> factors;
    for (std::size_t i = 0; i < gens.size(); ++i) {
      if (exps[i] == 0) continue;
      if (exps[i] > 64) return std::nullopt;
      if (exps[i] == 1) factors.push_back(gens[i]);
      else factors.push_back(Form::make(Kind::pow, {gens[i], Form::integer(std::to_string(exps[i]))}));
    }
    // π before the roots, whatever order the field keeps its generators in (tidy puts a square
    // root of an integer last): 2π³√15 and π∛2 print so however they were made
    std::stable_sort(factors.begin(), factors.end(), [](const Form& a, const Form& b) {
      auto is_pi = [](const Form& f) {
        return f.kind == Kind::pi || (f.kind == Kind::pow && f.args[0].kind == Kind::pi);
      };
      return is_pi(a) && !is_pi(b);
    });
    bool negative = fmpz_sgn(c.v) < 0;
    fmpz_abs(c.v, c.v);
    if (!fmpz_is_one(c.v) || factors.empty()) factors.insert(factors.begin(), Form::integer(fmpz_to_string(c.v)));
    Form term = factors.size() == 1 ? std::move(factors[0]) : tidy(Form::make(Kind::mul, std::move(factors)));
    parts.push_back(negative ? negate(std::move(term)) : std::move(term));
  }
  if (parts.size() == 1) return std::move(parts[0]);
  // 2√2 - 1 rather than -1 + 2√2
  if (parts[0].kind == Kind::neg && parts[1].kind != Kind::neg)
    std::rotate(parts.begin(), parts.begin() + 1, parts.end());
  return Form::make(Kind::add, std::move(parts));
}

// f = ±c·rest with c a positive integer; rest is empty when f is an integer.
struct Split {
  Fmpz c;
  std::optional<Form> rest;
  bool negative = false;
};

void split_coefficient(const Form& f, Split& out) {
  const Form* g = &f;
  if (g->kind == Kind::neg) {
    out.negative = true;
    g = &g->args[0];
  }
  Fmpz z;
  if (integer_value(*g, z)) {
    fmpz_abs(out.c.v, z.v);
    if (fmpz_sgn(z.v) < 0) out.negative = !out.negative;
    return;
  }
  if (g->kind == Kind::mul && integer_value(g->args[0], z) && fmpz_sgn(z.v) > 0) {
    fmpz_set(out.c.v, z.v);
    std::vector<Form> rest(g->args.begin() + 1, g->args.end());
    out.rest = rest.size() == 1 ? std::move(rest[0]) : Form::make(Kind::mul, std::move(rest));
    return;
  }
  fmpz_one(out.c.v);
  out.rest = *g;
}

// c·rest (c ≥ 1).
Form join_coefficient(const Fmpz& c, std::optional<Form> rest) {
  if (!rest) return Form::integer(fmpz_to_string(c.v));
  if (fmpz_is_one(c.v)) return std::move(*rest);
  std::vector<Form> factors{Form::integer(fmpz_to_string(c.v))};
  if (rest->kind == Kind::mul)
    for (auto& a : rest->args) factors.push_back(std::move(a));
  else
    factors.push_back(std::move(*rest));
  return Form::make(Kind::mul, std::move(factors));
}

// (c₁t₁ + c₂t₂ + …)/q with the integers' common factor cancelled: the tidying of the terms can
// bring one out (5√2·√6 is 10√3), after the polynomial's content was taken.
Form reduced_over_integer(Form f) {
  bool negative = f.kind == Kind::neg;
  Form g = negative ? Form(f.args[0]) : f;
  Fmpz q;
  if (g.kind != Kind::div || !integer_value(g.args[1], q) || fmpz_sgn(q.v) <= 0) return f;
  std::vector<Form> terms = g.args[0].kind == Kind::add ? g.args[0].args : std::vector<Form>{g.args[0]};
  std::vector<Split> splits(terms.size());
  Fmpz common;
  fmpz_set(common.v, q.v);
  for (std::size_t i = 0; i < terms.size(); ++i) {
    split_coefficient(terms[i], splits[i]);
    fmpz_gcd(common.v, common.v, splits[i].c.v);
  }
  if (fmpz_is_one(common.v)) return f;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    fmpz_divexact(splits[i].c.v, splits[i].c.v, common.v);
    Form t = join_coefficient(splits[i].c, std::move(splits[i].rest));
    terms[i] = splits[i].negative ? negate(std::move(t)) : std::move(t);
  }
  fmpz_divexact(q.v, q.v, common.v);
  Form num = terms.size() == 1 ? std::move(terms[0]) : Form::make(Kind::add, std::move(terms));
  Form out =
      fmpz_is_one(q.v) ? std::move(num) : Form::make(Kind::div, {std::move(num), Form::integer(fmpz_to_string(q.v))});
  return negative ? negate(std::move(out)) : out;
}

// x in a field generated by π and square roots, written as its polynomial (over an integer).
std::optional<Form> generic_field_form(const ca_struct* x, ca_ctx_struct* ctx, bool rationalize) {
  if (!ca_is_generic_elem(x, ctx)) return std::nullopt;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  std::vector<Form> gens;
  bool nested = false;  // a generator √y with y not an integer
  for (slong i = 0; i < CA_FIELD_LENGTH(field); ++i) {
    auto g = generator_form(CA_FIELD_EXT_ELEM(field, i), ctx);
    if (!g) return std::nullopt;
    nested = nested || CA_EXT_HEAD(CA_FIELD_EXT_ELEM(field, i)) == CA_Sqrt;
    gens.push_back(std::move(*g));
  }
  const fmpz_mpoly_ctx_struct* mctx = CA_FIELD_MCTX(field, ctx);
  const fmpz_mpoly_q_struct* f = CA_MPOLY_Q(x);
  // numerator and denominator without their common integer content: 2√7/28 is √7/14
  fmpz_mpoly_t n, d;
  fmpz_mpoly_init(n, mctx);
  fmpz_mpoly_init(d, mctx);
  fmpz_mpoly_set(n, fmpz_mpoly_q_numref(f), mctx);
  fmpz_mpoly_set(d, fmpz_mpoly_q_denref(f), mctx);
  Fmpz g, h;
  _fmpz_vec_content(g.v, n->coeffs, n->length);
  _fmpz_vec_content(h.v, d->coeffs, d->length);
  fmpz_gcd(g.v, g.v, h.v);
  if (!fmpz_is_zero(g.v) && !fmpz_is_one(g.v)) {
    fmpz_mpoly_scalar_divexact_fmpz(n, n, g.v, mctx);
    fmpz_mpoly_scalar_divexact_fmpz(d, d, g.v, mctx);
  }
  if (fmpz_sgn(d->coeffs + 0) < 0) {
    fmpz_mpoly_neg(n, n, mctx);
    fmpz_mpoly_neg(d, d, mctx);
  }
  std::optional<Form> num = polynomial_form(n, gens, mctx);
  std::optional<Form> den = polynomial_form(d, gens, mctx);
  fmpz_mpoly_clear(n, mctx);
  fmpz_mpoly_clear(d, mctx);
  if (!num || !den) return std::nullopt;
  Form out;
  Fmpz q;
  if (integer_value(*den, q) && fmpz_sgn(q.v) > 0) {
    // c·rest / q reduced (√2·√14/28 is 2√7/28 is √7/14), and a single surd b√D/q in the
    // document's style 1/(k√D), as quadratic_form writes it
    Split sp;
    split_coefficient(*num, sp);
    Fmpz g;
    fmpz_gcd(g.v, sp.c.v, q.v);
    fmpz_divexact(sp.c.v, sp.c.v, g.v);
    fmpz_divexact(q.v, q.v, g.v);
    Fmpz radicand, zero;
    if (sp.rest && sp.rest->kind == Kind::sqrt && integer_value(sp.rest->args[0], radicand)) {
      if (sp.negative) fmpz_neg(sp.c.v, sp.c.v);
      out = quadratic_form(zero.v, sp.c.v, radicand.v, q.v, rationalize);
    } else {
      out = join_coefficient(sp.c, std::move(sp.rest));
      if (!fmpz_is_one(q.v)) out = Form::make(Kind::div, {std::move(out), Form::integer(fmpz_to_string(q.v))});
      if (sp.negative) out = negate(std::move(out));
    }
  } else if (den->kind == Kind::integer && den->text == "1") {
    out = std::move(*num);
  } else if (num->kind == Kind::neg) {
    out = negate(Form::make(Kind::div, {std::move(num->args[0]), std::move(*den)}));
  } else {
    out = Form::make(Kind::div, {std::move(*num), std::move(*den)});
  }
  out = reduced_over_integer(std::move(out));
  if (nested && form_width(out) > k_max_form_width) return std::nullopt;
  // The tidying rules are identities, but check the written form against the value anyway.
  if (!denotes(out, x, ctx)) return std::nullopt;
  return out;
}

// x in a field Q(ⁿ√(C/L)) (∛2 + 1, 264∛4/5) as its polynomial in the root: Σ qᵢ ⁿ√(cⁱ) over one
// denominator, with c = C·Lⁿ⁻¹ an integer, so that ⁿ√(C/L) = ⁿ√c / L.
std::optional<Form> root_field_form(const ca_struct* x, ca_ctx_struct* ctx) {
  if (!ca_is_nf_elem(x, ctx)) return std::nullopt;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  BinomialRoot root;
  Fmpz lead;
  if (!binomial_root(CA_FIELD_NF_QQBAR(field), root, lead) || root.index < 3) return std::nullopt;
  if (fmpz_bits(root.radicand.v) * static_cast<ulong>(root.index) > 256) return std::nullopt;
  fmpq_poly_t p;
  fmpq_poly_init(p);
  nf_elem_get_fmpq_poly(p, CA_NF_ELEM(x), CA_FIELD_NF(field));
  // term i: (coefficient / Lⁱ) · k·ⁿ√m, with root_form's ⁿ√(cⁱ) = k·ⁿ√m
  std::vector<std::pair<Fmpq, std::optional<Form>>> parts(static_cast<std::size_t>(fmpq_poly_length(p)));
  Fmpz den;
  fmpz_one(den.v);
  for (slong i = 0; i < fmpq_poly_length(p); ++i) {
    auto& [q, atom] = parts[static_cast<std::size_t>(i)];
    fmpq_poly_get_coeff_fmpq(q.v, p, i);
    if (fmpq_is_zero(q.v)) continue;
    Fmpz li;
    fmpz_pow_ui(li.v, lead.v, static_cast<ulong>(i));
    fmpq_div_fmpz(q.v, q.v, li.v);
    if (i > 0) {
      Form r = root_form(root, static_cast<ulong>(i));
      Fmpz k;
      if (r.kind == Kind::mul && integer_value(r.args[0], k)) {
        fmpq_mul_fmpz(q.v, q.v, k.v);
        r = Form(r.args[1]);
      } else if (integer_value(r, k)) {
        fmpq_poly_clear(p);
        return std::nullopt;  // a rational power below n: the generator's degree is not n
      }
      atom = std::move(r);
    }
    fmpz_lcm(den.v, den.v, fmpq_denref(q.v));
  }
  fmpq_poly_clear(p);
  std::vector<Form> terms;
  for (auto& [q, atom] : parts) {
    if (fmpq_is_zero(q.v)) continue;
    Fmpz b;
    fmpz_divexact(b.v, den.v, fmpq_denref(q.v));
    fmpz_mul(b.v, b.v, fmpq_numref(q.v));
    Fmpz abs_b;
    fmpz_abs(abs_b.v, b.v);
    Form term = !atom ? Form::integer(fmpz_to_string(abs_b.v)) : scale(std::move(*atom), abs_b.v);
    terms.push_back(fmpz_sgn(b.v) < 0 ? negate(std::move(term)) : std::move(term));
  }
  if (terms.empty()) return std::nullopt;
  if (terms.size() > 1 && terms[0].is_negative() && !terms[1].is_negative())
    std::rotate(terms.begin(), terms.begin() + 1, terms.end());
  Form out = terms.size() == 1 ? std::move(terms[0]) : Form::make(Kind::add, std::move(terms));
  if (!fmpz_is_one(den.v)) {
    bool negative = out.kind == Kind::neg;
    if (negative) out = Form(out.args[0]);
    out = Form::make(Kind::div, {std::move(out), Form::integer(fmpz_to_string(den.v))});
    if (negative) out = negate(std::move(out));
  }
  if (!denotes(out, x, ctx)) return std::nullopt;
  return out;
}

bool radical_cos(ca_t out, long k, long n, ca_ctx_struct* ctx);

// x in a field one of whose generators is a cosine cos(pπ/q) of a constructible polygon (the
// trigonometry of a rotation about an axis with a square root in its norm: R(rot([1,2,3], π/6),
// x)), rewritten with that cosine in radicals, so that the field is one of roots alone.
std::optional<Form> radicalized_form(const ca_struct* x, ca_ctx_struct* ctx, bool rationalize) {
  if (!ca_is_generic_elem(x, ctx)) return std::nullopt;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  slong n = CA_FIELD_LENGTH(field);
  std::vector<ca_struct> slots(static_cast<std::size_t>(n));
  for (auto& v : slots) ca_init(&v, ctx);
  ca_ptr values = slots.data();
  bool changed = false, ok = true;
  for (slong i = 0; ok && i < n; ++i) {
    ca_ext_srcptr e = CA_FIELD_EXT_ELEM(field, i);
    slong p;
    ulong q;
    if (CA_EXT_IS_QQBAR(e) && qqbar_degree(CA_EXT_QQBAR(e)) > 2 && qqbar_acos_pi(&p, &q, CA_EXT_QQBAR(e)) &&
        radical_cos(values + i, p, static_cast<long>(q), ctx)) {
      changed = true;
    } else if (CA_EXT_IS_QQBAR(e)) {
      ca_set_qqbar(values + i, CA_EXT_QQBAR(e), ctx);
    } else if (CA_EXT_HEAD(e) == CA_Pi) {
      ca_pi(values + i, ctx);
    } else if (CA_EXT_HEAD(e) == CA_Sqrt && CA_EXT_FUNC_NARGS(e) == 1) {
      ca_sqrt(values + i, CA_EXT_FUNC_ARGS(e), ctx);
    } else {
      ok = false;
    }
  }
  std::optional<Form> out;
  if (ok && changed) {
    const fmpz_mpoly_ctx_struct* mctx = CA_FIELD_MCTX(field, ctx);
    const fmpz_mpoly_q_struct* f = CA_MPOLY_Q(x);
    std::vector<ulong> exps(static_cast<std::size_t>(n));
    auto value_of = [&](ca_t acc, const fmpz_mpoly_struct* poly) {
      ca_zero(acc, ctx);
      ca_t term, power;
      ca_init(term, ctx);
      ca_init(power, ctx);
      Fmpz c;
      for (slong t = 0; t < fmpz_mpoly_length(poly, mctx); ++t) {
        fmpz_mpoly_get_term_coeff_fmpz(c.v, poly, t, mctx);
        fmpz_mpoly_get_term_exp_ui(exps.data(), poly, t, mctx);
        ca_set_fmpz(term, c.v, ctx);
        for (slong i = 0; i < n; ++i) {
          if (exps[static_cast<std::size_t>(i)] == 0) continue;
          ca_pow_ui(power, values + i, exps[static_cast<std::size_t>(i)], ctx);
          ca_mul(term, term, power, ctx);
        }
        ca_add(acc, acc, term, ctx);
      }
      ca_clear(term, ctx);
      ca_clear(power, ctx);
    };
    ca_t num, den;
    ca_init(num, ctx);
    ca_init(den, ctx);
    value_of(num, fmpz_mpoly_q_numref(f));
    value_of(den, fmpz_mpoly_q_denref(f));
    ca_div(num, num, den, ctx);
    if (ca_check_equal(num, x, ctx) == T_TRUE) out = exact_form(num, ctx, rationalize);
    ca_clear(num, ctx);
    ca_clear(den, ctx);
  }
  for (auto& v : slots) ca_clear(&v, ctx);
  return out;
}

// Whether x's field has a square root of anything but an integer among its generators.
bool has_nested_root(const ca_struct* x, ca_ctx_struct* ctx) {
  if (!ca_is_generic_elem(x, ctx)) return false;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  for (slong i = 0; i < CA_FIELD_LENGTH(field); ++i)
    if (CA_EXT_HEAD(CA_FIELD_EXT_ELEM(field, i)) == CA_Sqrt) return true;
  return false;
}

// x written from its field alone: a rational, an element of Q(√D), of Q(ⁿ√c), or of a field
// generated by π and roots.
std::optional<Form> exact_form(const ca_struct* x, ca_ctx_struct* ctx, bool rationalize) {
  if (ca_is_qq_elem(x, ctx)) return rational_form(CA_FMPQ_NUMREF(x), CA_FMPQ_DENREF(x));
  Fmpq a, b;
  Fmpz d;
  if (quadratic_coordinates(x, ctx, a, b, d)) return quadratic_from_coordinates(a, b, d, rationalize);
  if (auto f = root_field_form(x, ctx)) return f;
  return generic_field_form(x, ctx, rationalize);
}

}  // namespace

std::string Number::decimal(int digits) const {
  if (kind_ == Kind::symbolic) needs_numbers(*this);
  Arb ball;
  if (kind_ == Kind::approximate)
    arb_set(ball.v, Inspector::ball(*this));
  else
    to_ball(ball.v, *this, static_cast<slong>(digits * 3.33) + 64);
  return arb_decimal(ball.v, digits);
}

namespace {

// A value of a field of exact trigonometry Q(cos(π/N)) as ±cos(α) or ±sin(β), the angle the
// smaller (cos(π/36), sin(π/36), as the lecture writes cos θ/2 and sin θ/2); checked exactly.
std::optional<Form> trig_form(const Number& x) {
  if (trig_order(x) == 0) return std::nullopt;
  bool negative = x.sign() < 0;
  Fmpq t;  // |x| = cos(tπ), t ∈ [0, 1/2]
  if (!trig_field_acos(negative ? -x : x, t)) return std::nullopt;
  // cos(tπ) = sin((1/2 − t)π): the sine when that angle is the smaller one
  Fmpq quarter;
  fmpq_set_si(quarter.v, 1, 4);
  bool as_sine = fmpq_cmp(t.v, quarter.v) > 0;
  if (as_sine) {
    Fmpq half;
    fmpq_set_si(half.v, 1, 2);
    fmpq_sub(t.v, half.v, t.v);
  }
  Form f = Form::make(as_sine ? Form::Kind::sin : Form::Kind::cos, {pi_form(fmpq_numref(t.v), fmpq_denref(t.v))});
  return negative ? negate(std::move(f)) : f;
}

// x = y/√D with y = ±cos(α) or ±sin(β) in a field of trigonometry: the lecture's sin θ/2 v̂ for
// an integer axis v, such as sin(π/36)/√14.
std::optional<Form> over_surd_form(const Number& x) {
  if (!x.is_exact()) return std::nullopt;
  ca_ctx_struct* ctx = raw(x.context());
  const ca_struct* v = Inspector::ca(x);
  if (trig_order(x) != 0) {
    // √2 and √3 are in the fields of trigonometry themselves: sin(π/36)/√2 is in Q(cos(π/36))
    for (long d : {2L, 3L}) {
      Number root = sqrt(Number::integer(x.context(), d));
      if (auto f = trig_form(x * root))
        return Form::make(Kind::div, {std::move(*f), Form::make(Kind::sqrt, {Form::integer(std::to_string(d))})});
    }
    return std::nullopt;
  }
  if (!ca_is_generic_elem(v, ctx)) return std::nullopt;
  ca_field_srcptr field = CA_FIELD(v, ctx);
  for (slong i = 0; i < CA_FIELD_LENGTH(field); ++i) {
    ca_ext_srcptr e = CA_FIELD_EXT_ELEM(field, i);
    if (!CA_EXT_IS_QQBAR(e)) continue;
    auto root = generator_form(e, ctx);
    if (!root || root->kind != Kind::sqrt) continue;
    Number y = Inspector::blank(x.context());
    ca_set_qqbar(Inspector::ca(y), CA_EXT_QQBAR(e), ctx);
    y *= x;
    ca_condense_field(Inspector::ca(y), ctx);  // √D gone from y: down to the field of trigonometry
    if (auto f = trig_form(y)) return Form::make(Kind::div, {std::move(*f), std::move(*root)});
  }
  return std::nullopt;
}

// ---- elements of the fields of trigonometry Q(cos(π/N)) in closed form ----
//
// x ∈ Q(cos(π/N)) of degree d is one rational combination Σ r_k cos(kπ/N), k < d: T_k(cos(π/N)) =
// cos(kπ/N) has degree k, so the Chebyshev polynomials T_0 … T_{d−1} are a basis as much as the
// powers of the generator are. That sum is one closed form (cos²(π/7) = 1/2 + cos(2π/7)/2). Where
// the regular 2N-gon is constructible (N = 2^a·m, m | 15), each cos(kπ/N) is also a radical, by
// half angles down to cos(jπ/m): the sum of those radicals, added up by Calcium in the field of
// square roots they generate, is the other (cos²(π/24) = (4+√6+√2)/8). The printer takes the
// shorter; both are checked against x exactly.

std::size_t form_width(const Form& f) {
  std::size_t w = 0;
  for (const auto& a : f.args) w += form_width(a);
  switch (f.kind) {
    case Kind::integer:
    case Kind::decimal:
    case Kind::symbol: return w + f.text.size();
    case Kind::neg: return w + 1;
    case Kind::add: return w + 3 * (f.args.size() - 1) + 2;
    case Kind::mul: return w + f.args.size() - 1;
    case Kind::div: return w + 3;
    case Kind::sqrt:
    case Kind::root: return w + 3;
    case Kind::pow: return w + 1;
    case Kind::pi: return 1;
    case Kind::cos:
    case Kind::sin: return w + 5;
  }
  return w;
}

// The coordinates r_0 … r_{d−1} of x ∈ Q(cos(π/N)) (Calcium's field of degree d ≥ 3 over the
// generator cos(π/N)) in the basis cos(kπ/N), as the coefficients of an fmpq_poly.
bool chebyshev_coordinates(const ca_struct* x, fmpq_poly_t r) {
  const nf_struct* nf = CA_FIELD_NF(CA_FIELD(x, nullptr));
  if (fmpq_poly_degree(nf->pol) < 3) return false;  // quadratic fields are written over √D
  fmpq_poly_t p, t;
  fmpz_poly_t cheb;
  fmpq_poly_init(p);
  fmpq_poly_init(t);
  fmpz_poly_init(cheb);
  nf_elem_get_fmpq_poly(p, CA_NF_ELEM(x), nf);
  fmpq_poly_zero(r);
  Fmpq c;
  for (slong m = fmpq_poly_degree(p); m >= 1; --m) {
    fmpq_poly_get_coeff_fmpq(c.v, p, m);
    if (fmpq_is_zero(c.v)) continue;
    fmpq_div_2exp(c.v, c.v, static_cast<ulong>(m - 1));  // T_m has leading coefficient 2^(m−1)
    fmpq_poly_set_coeff_fmpq(r, m, c.v);
    fmpz_poly_chebyshev_t(cheb, static_cast<ulong>(m));
    fmpq_poly_set_fmpz_poly(t, cheb);
    fmpq_poly_scalar_mul_fmpq(t, t, c.v);
    fmpq_poly_sub(p, p, t);
  }
  fmpq_poly_get_coeff_fmpq(c.v, p, 0);
  fmpq_poly_set_coeff_fmpq(r, 0, c.v);
  fmpq_poly_clear(p);
  fmpq_poly_clear(t);
  fmpz_poly_clear(cheb);
  return true;
}

// √y, denested where y = a + b√D with a² − b²D = s² a rational square: √((a+s)/2) ± √((a−s)/2)
// (√(2+√3) = (√6+√2)/2), else Calcium's square root.
void denested_sqrt(ca_t out, const ca_struct* y, ca_ctx_struct* ctx) {
  Fmpq a, b, disc, t;
  Fmpz d;
  if (quadratic_coordinates(y, ctx, a, b, d)) {
    fmpq_mul(disc.v, a.v, a.v);
    fmpq_mul(t.v, b.v, b.v);
    fmpq_mul_fmpz(t.v, t.v, d.v);
    fmpq_sub(disc.v, disc.v, t.v);
    if (fmpq_sgn(disc.v) >= 0 && fmpz_is_square(fmpq_numref(disc.v)) && fmpz_is_square(fmpq_denref(disc.v))) {
      Fmpq s, u, w;
      fmpz_sqrt(fmpq_numref(s.v), fmpq_numref(disc.v));
      fmpz_sqrt(fmpq_denref(s.v), fmpq_denref(disc.v));
      fmpq_add(u.v, a.v, s.v);
      fmpq_div_2exp(u.v, u.v, 1);
      fmpq_sub(w.v, a.v, s.v);
      fmpq_div_2exp(w.v, w.v, 1);
      if (fmpq_sgn(u.v) >= 0 && fmpq_sgn(w.v) >= 0) {
        ca_t ru, rw;
        ca_init(ru, ctx);
        ca_init(rw, ctx);
        ca_set_fmpq(ru, u.v, ctx);
        ca_sqrt(ru, ru, ctx);
        ca_set_fmpq(rw, w.v, ctx);
        ca_sqrt(rw, rw, ctx);
        if (fmpq_sgn(b.v) >= 0)
          ca_add(out, ru, rw, ctx);
        else
          ca_sub(out, ru, rw, ctx);
        ca_clear(ru, ctx);
        ca_clear(rw, ctx);
        return;
      }
    }
  }
  ca_sqrt(out, y, ctx);
}

// cos(kπ/m) and sin(kπ/m) for m ∈ {1, 3, 5} in radicals, k any integer.
void base_cos_sin(ca_t c, ca_t s, long k, long m, ca_ctx_struct* ctx) {
  k %= 2 * m;
  if (k < 0) k += 2 * m;
  // cos by the table for k ≤ m, then cos(kπ/m) = cos((2m−k)π/m), sin(kπ/m) = −sin((2m−k)π/m)
  bool lower = k > m;
  long j = lower ? 2 * m - k : k;
  ca_t r5;
  ca_init(r5, ctx);
  ca_sqrt_ui(r5, 5, ctx);
  if (m == 1) {
    ca_set_si(c, j == 0 ? 1 : -1, ctx);
    ca_zero(s, ctx);
  } else if (m == 3) {
    static const long num[] = {2, 1, -1, -2};
    ca_set_si(c, num[j], ctx);
    ca_div_ui(c, c, 2, ctx);
    if (j == 0 || j == 3) {
      ca_zero(s, ctx);
    } else {
      ca_sqrt_ui(s, 3, ctx);
      ca_div_ui(s, s, 2, ctx);
    }
  } else {
    // cos(π/5) = (1+√5)/4, cos(2π/5) = (√5−1)/4; sin(π/5) = √(10−2√5)/4, sin(2π/5) = √(10+2√5)/4
    long i = j <= 2 ? j : 5 - j;  // cos(jπ/5) = −cos((5−j)π/5), sin the same
    if (i == 0) {
      ca_one(c, ctx);
      ca_zero(s, ctx);
    } else {
      ca_set(c, r5, ctx);
      if (i == 1)
        ca_add_ui(c, c, 1, ctx);
      else
        ca_sub_ui(c, c, 1, ctx);
      ca_div_ui(c, c, 4, ctx);
      ca_mul_si(s, r5, i == 1 ? -2 : 2, ctx);
      ca_add_ui(s, s, 10, ctx);
      ca_sqrt(s, s, ctx);
      ca_div_ui(s, s, 4, ctx);
    }
    if (j > 2) ca_neg(c, c, ctx);
  }
  if (lower) ca_neg(s, s, ctx);
  ca_clear(r5, ctx);
}

// cos(kπ/N) in radicals when the odd part of N divides 15: false otherwise.
bool radical_cos(ca_t out, long k, long n, ca_ctx_struct* ctx) {
  k %= 2 * n;
  if (k < 0) k += 2 * n;
  if (k > n) k = 2 * n - k;  // cos is even and 2π-periodic: k ∈ [0, N]
  long g = static_cast<long>(n_gcd(static_cast<ulong>(k), static_cast<ulong>(n)));
  if (g > 1) {
    k /= g;
    n /= g;
  }
  if (n % 2 == 1) {
    if (15 % n != 0) return false;
    ca_t s;
    ca_init(s, ctx);
    if (n == 15) {
      // kπ/15 = 2kπ/5 − kπ/3: cos(a − b) = cos a cos b + sin a sin b
      ca_t c5, s5, c3, s3;
      ca_init(c5, ctx);
      ca_init(s5, ctx);
      ca_init(c3, ctx);
      ca_init(s3, ctx);
      base_cos_sin(c5, s5, 2 * k, 5, ctx);
      base_cos_sin(c3, s3, k, 3, ctx);
      ca_mul(out, c5, c3, ctx);
      ca_mul(s, s5, s3, ctx);
      ca_add(out, out, s, ctx);
      ca_clear(c5, ctx);
      ca_clear(s5, ctx);
      ca_clear(c3, ctx);
      ca_clear(s3, ctx);
    } else {
      base_cos_sin(out, s, k, n, ctx);
    }
    ca_clear(s, ctx);
    return true;
  }
  // N even: cos(kπ/N) = ±√(2 + 2cos(kπ/(N/2)))/2, the sign that of cos on [0, π] (the classic
  // cos(π/16) = √(2+√(2+√2))/2)
  if (2 * k == n) {
    ca_zero(out, ctx);
    return true;
  }
  ca_t half;
  ca_init(half, ctx);
  bool ok = radical_cos(half, k, n / 2, ctx);
  if (ok) {
    ca_mul_ui(half, half, 2, ctx);
    ca_add_ui(half, half, 2, ctx);
    denested_sqrt(out, half, ctx);
    ca_div_ui(out, out, 2, ctx);
    if (2 * k > n) ca_neg(out, out, ctx);
  }
  ca_clear(half, ctx);
  return ok;
}

// The forms of x ∈ Q(cos(π/N)) as a sum over the cosines and as a sum of radicals (each checked
// against x, each only where it exists).
struct TrigSums {
  std::optional<Form> cosines, radicals;
};

TrigSums trig_sum_forms(const Number& x, long n, bool rationalize) {
  TrigSums out;
  Context& c = x.context();
  ca_ctx_struct* ctx = raw(c);
  const ca_struct* v = Inspector::ca(x);
  fmpq_poly_t r;
  fmpq_poly_init(r);
  if (!chebyshev_coordinates(v, r)) {
    fmpq_poly_clear(r);
    return out;
  }
  Fmpq rk;
  // Σ r_k cos(kπ/N): the cosines of a rational or quadratic value (cos(π/3), cos(π/4)) as their
  // values, the rest as cos(pπ/q) in lowest terms
  {
    Number constant = Number::integer(c, 0);
    std::vector<Form> terms;
    for (slong k = 1; k <= fmpq_poly_degree(r); ++k) {
      fmpq_poly_get_coeff_fmpq(rk.v, r, k);
      if (fmpq_is_zero(rk.v)) continue;
      Fmpz p, q;
      fmpz_set_si(p.v, k);
      fmpz_set_si(q.v, n);
      Fmpz g;
      fmpz_gcd(g.v, p.v, q.v);
      fmpz_divexact(p.v, p.v, g.v);
      fmpz_divexact(q.v, q.v, g.v);
      Number coeff = Inspector::blank(c);
      ca_set_fmpq(Inspector::ca(coeff), rk.v, ctx);
      if (fmpz_cmp_ui(q.v, 6) <= 0 && fmpz_cmp_ui(q.v, 5) != 0) {
        // cos(pπ/q) for q ≤ 4 or 6 is rational or in Q(√2), Q(√3)
        Number term = Inspector::blank(c);
        trig_value(Inspector::ca(term), c, fmpz_get_si(p.v), fmpz_get_si(q.v));
        constant += coeff * term;
        continue;
      }
      Form atom = Form::make(Kind::cos, {pi_form(p.v, q.v)});
      Fmpz abs_num;
      fmpz_abs(abs_num.v, fmpq_numref(rk.v));
      Form term = fmpz_is_one(abs_num.v) ? std::move(atom)
                                         : Form::make(Kind::mul, {Form::integer(fmpz_to_string(abs_num.v)), atom});
      if (!fmpz_is_one(fmpq_denref(rk.v)))
        term = Form::make(Kind::div, {std::move(term), Form::integer(fmpz_to_string(fmpq_denref(rk.v)))});
      if (fmpq_sgn(rk.v) < 0) term = negate(std::move(term));
      terms.push_back(std::move(term));
    }
    fmpq_poly_get_coeff_fmpq(rk.v, r, 0);
    Number r0 = Inspector::blank(c);
    ca_set_fmpq(Inspector::ca(r0), rk.v, ctx);
    constant += r0;
    if (!constant.is_zero()) {
      auto f = exact_form(Inspector::ca(constant), ctx, rationalize);
      if (f)
        terms.insert(terms.begin(), std::move(*f));
      else
        terms.clear();
    }
    if (!terms.empty()) {
      // 2cos(π/7) - 1 rather than -1 + 2cos(π/7)
      if (terms.size() > 1 && terms[0].is_negative() && !terms[1].is_negative())
        std::rotate(terms.begin(), terms.begin() + 1, terms.end());
      out.cosines = terms.size() == 1 ? std::move(terms[0]) : Form::make(Kind::add, std::move(terms));
    }
    // a rational plus one cos or sin, where that is shorter: 1 + sin(π/36)
    fmpq_poly_get_coeff_fmpq(rk.v, r, 0);
    if (!fmpq_is_zero(rk.v)) {
      Number rest = x - r0;
      if (auto f = trig_form(rest)) {
        Form sum = Form::make(Kind::add, {rational_form(fmpq_numref(rk.v), fmpq_denref(rk.v)), std::move(*f)});
        if (sum.args[0].is_negative() && !sum.args[1].is_negative()) std::swap(sum.args[0], sum.args[1]);
        if (!out.cosines || form_width(sum) < form_width(*out.cosines)) out.cosines = std::move(sum);
      }
    }
  }
  // Σ r_k·(cos(kπ/N) in radicals), added up in the field of the radicals
  if (n_euler_phi(static_cast<ulong>(2 * n)) <= 32) {  // degree φ(2N)/2 ≤ 16
    ca_t sum, term;
    ca_init(sum, ctx);
    ca_init(term, ctx);
    bool ok = true;
    for (slong k = 0; ok && k <= fmpq_poly_degree(r); ++k) {
      fmpq_poly_get_coeff_fmpq(rk.v, r, k);
      if (fmpq_is_zero(rk.v)) continue;
      ok = radical_cos(term, k, n, ctx);
      if (!ok) break;
      ca_mul_fmpq(term, term, rk.v, ctx);
      ca_add(sum, sum, term, ctx);
    }
    if (ok && ca_check_equal(sum, v, ctx) == T_TRUE) out.radicals = exact_form(sum, ctx, rationalize);
    ca_clear(sum, ctx);
    ca_clear(term, ctx);
  }
  fmpq_poly_clear(r);
  return out;
}

// The largest field degree whose values the printer turns into qqbars (minimal polynomials) to
// look for a radical or trigonometric form: past it, printing would cost more than the arithmetic.
constexpr double k_print_qqbar_degree = 16.0;


}  // namespace

Form Number::form(int digits, bool rationalize) const {
  if (kind_ == Kind::symbolic) return symbolic_form(*this, digits, rationalize);
  if (kind_ == Kind::approximate) return decimal_form(*this, digits);
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  // A field of π and roots of integers prints straight from its polynomial; one with a root of a
  // sum among its generators (√(5+2√2)) is one candidate among the rest.
  std::optional<Form> direct = exact_form(x, ctx, rationalize);
  if (direct && !has_nested_root(x, ctx)) return *direct;
  bool small = field_degree(x) <= k_print_qqbar_degree || context().limits.strict;
  Qqbar v;
  bool algebraic = small && ca_get_qqbar(v.v, x, ctx);
  if (algebraic) {
    slong degree = qqbar_degree(v.v);
    if (degree == 1) {
      Fmpq r;
      qqbar_get_fmpq(r.v, v.v);
      return rational_form(fmpq_numref(r.v), fmpq_denref(r.v));
    }
    if (degree == 2) {
      Fmpz a, b, c, q;
      qqbar_get_quadratic(a.v, b.v, c.v, q.v, v.v, 0);  // no factoring: it could take minutes
      if (fmpz_sgn(c.v) > 0) {
        Fmpq fa, fb;
        fmpq_set_fmpz_frac(fa.v, a.v, q.v);
        fmpq_set_fmpz_frac(fb.v, b.v, q.v);
        return quadratic_from_coordinates(fa, fb, c, rationalize);
      }
    }
    // Calcium's radical formula, as the document writes cos(π/8) = √(2+√2)/2
    if (degree <= 8)
      if (auto f = radical_form(v.v, x, ctx)) {
        if (!direct || form_width(*f) <= form_width(*direct)) return *f;
      }
  }
  // a single cos or sin, or one over a square root: sin(π/36), sin(11π/60)/√5
  if (auto f = trig_form(*this)) return *f;
  if (auto f = over_surd_form(*this)) return *f;
  // otherwise the shortest of the sums that exist (the earlier on a tie): the value with its
  // cosines in radicals, the sum of radicals of a field of trigonometry, the sum of cosines
  // (past k_max_form_width only under :exact strict, which prints the exact form however long)
  std::optional<Form> best;
  const bool any_width = context().limits.strict;
  auto consider = [&best, any_width](std::optional<Form> f) {
    if (f && (any_width || form_width(*f) <= k_max_form_width) && (!best || form_width(*f) < form_width(*best)))
      best = std::move(f);
  };
  consider(std::move(direct));
  consider(radicalized_form(x, ctx, rationalize));
  if (long n = trig_order(*this); n != 0) {
    TrigSums sums = trig_sum_forms(*this, n, rationalize);
    consider(std::move(sums.radicals));
    consider(std::move(sums.cosines));
  }
  if (best) return *best;
  if (algebraic) {
    slong p;
    ulong q;
    if (qqbar_acos_pi(&p, &q, v.v)) {
      Fmpz fp, fq;
      fmpz_set_si(fp.v, p);
      fmpz_set_ui(fq.v, q);
      return Form::make(Form::Kind::cos, {pi_form(fp.v, fq.v)});
    }
  }
  Fmpq r;
  if (!ca_is_nf_elem(x, ctx) && as_pi_multiple(*this, r)) return pi_form(fmpq_numref(r.v), fmpq_denref(r.v));
  return decimal_form(*this, digits);
}

namespace {

// base·r for a rational r, written from base's form: 2·(1/√30) is 2/√30, 3·(√(28-14√2)/28) is
// 3√(28-14√2)/28, with the integers of numerator and denominator reduced.
Form scaled(const Form& base, const fmpq_t r) {
  const Form* b = &base;
  bool negative = fmpz_sgn(fmpq_numref(r)) < 0;
  if (b->kind == Kind::neg) {
    negative = !negative;
    b = &b->args[0];
  }
  const Form* num = b;
  const Form* den = nullptr;
  if (b->kind == Kind::div) {
    num = &b->args[0];
    den = &b->args[1];
  }
  Split n, d;
  split_coefficient(*num, n);
  if (den != nullptr)
    split_coefficient(*den, d);
  else
    fmpz_one(d.c.v);
  negative = negative != (n.negative != d.negative);
  Fmpz p, g;
  fmpz_abs(p.v, fmpq_numref(r));
  fmpz_mul(n.c.v, n.c.v, p.v);
  fmpz_mul(d.c.v, d.c.v, fmpq_denref(r));
  fmpz_gcd(g.v, n.c.v, d.c.v);
  fmpz_divexact(n.c.v, n.c.v, g.v);
  fmpz_divexact(d.c.v, d.c.v, g.v);
  Form out = join_coefficient(n.c, std::move(n.rest));
  if (d.rest || !fmpz_is_one(d.c.v))
    out = Form::make(Kind::div, {std::move(out), join_coefficient(d.c, std::move(d.rest))});
  return negative ? negate(std::move(out)) : out;
}

}  // namespace

std::vector<Form> forms_alike(const std::vector<const Number*>& xs, int digits, bool rationalize) {
  std::vector<Form> forms;
  std::vector<std::size_t> irrational;  // exact components that are not rational
  for (std::size_t i = 0; i < xs.size(); ++i) {
    forms.push_back(xs[i]->form(digits, rationalize));
    if (xs[i]->is_exact() && !xs[i]->is_symbolic() && !xs[i]->is_rational()) irrational.push_back(i);
  }
  // a rational multiple of an earlier component with a closed form is written from that one's
  std::vector<bool> done(xs.size(), false);
  for (std::size_t a = 0; a < irrational.size(); ++a) {
    std::size_t i = irrational[a];
    if (done[i] || forms[i].kind == Kind::decimal) continue;
    for (std::size_t b = a + 1; b < irrational.size(); ++b) {
      std::size_t j = irrational[b];
      if (done[j]) continue;
      Number ratio = *xs[j] / *xs[i];
      if (!ratio.is_exact() || !ca_is_qq_elem(Inspector::ca(ratio), raw(ratio.context()))) continue;
      forms[j] = scaled(forms[i], CA_FMPQ(Inspector::ca(ratio)));
      done[j] = true;
    }
  }
  // where one has no closed form (a ball, or an exact value with none), every one is a decimal
  bool any_ball = false;
  for (const Number* x : xs) any_ball = any_ball || !x->is_exact();
  for (std::size_t i : irrational)
    if (any_ball || forms[i].kind == Kind::decimal) {
      for (std::size_t j : irrational) forms[j] = decimal_form(*xs[j], digits);
      break;
    }
  return forms;
}

}  // namespace qc::number
