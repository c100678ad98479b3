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
    // not simplified: put the pieces back in their order
    std::vector<Form> factors;
    if (!fmpz_is_one(coeff.v) || others.empty()) factors.push_back(integer_form(coeff.v));
    for (auto& o : others) factors.push_back(std::move(o));
    if (roots == 1) factors.push_back(Form::make(Kind::sqrt, {Form::integer(fmpz_to_string(radicand.v))}));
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

std::optional<Form> radical_form(const qqbar_t v, const ca_struct* exact, ca_ctx_struct* ctx) {
  Fexpr formula;
  ulong flags = QQBAR_FORMULA_ALL & ~(QQBAR_FORMULA_GAUSSIANS | QQBAR_FORMULA_CYCLOTOMICS);
  if (!qqbar_get_fexpr_formula(formula.v, v, flags)) return std::nullopt;
  auto form = from_fexpr(formula.v);
  if (!form) return std::nullopt;
  Form tidied = tidy(std::move(*form));
  ca_t back;
  ca_init(back, ctx);
  bool ok = evaluate(back, tidied, ctx) && ca_check_equal(back, exact, ctx) == T_TRUE;
  ca_clear(back, ctx);
  if (!ok) return std::nullopt;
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

// A generator of a Calcium field written as a Form: π, or √c for a qqbar whose minimal
// polynomial is x² − c with its positive root. Anything else has no simple name here.
std::optional<Form> generator_form(ca_ext_srcptr ext) {
  if (CA_EXT_HEAD(ext) == CA_Pi) return Form::make(Kind::pi, {});
  if (!CA_EXT_IS_QQBAR(ext)) return std::nullopt;
  const qqbar_struct* g = CA_EXT_QQBAR(ext);
  if (qqbar_degree(g) != 2 || qqbar_sgn_re(g) <= 0) return std::nullopt;
  Fmpz a, b, c, q;
  qqbar_get_quadratic(a.v, b.v, c.v, q.v, g, 0);
  if (!fmpz_is_zero(a.v) || !fmpz_is_one(b.v) || !fmpz_is_one(q.v) || fmpz_sgn(c.v) <= 0) return std::nullopt;
  return Form::make(Kind::sqrt, {Form::integer(fmpz_to_string(c.v))});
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

// x in a field generated by π and square roots, written as its polynomial (over an integer).
std::optional<Form> generic_field_form(const ca_struct* x, ca_ctx_struct* ctx, bool rationalize) {
  if (!ca_is_generic_elem(x, ctx)) return std::nullopt;
  ca_field_srcptr field = CA_FIELD(x, ctx);
  std::vector<Form> gens;
  for (slong i = 0; i < CA_FIELD_LENGTH(field); ++i) {
    auto g = generator_form(CA_FIELD_EXT_ELEM(field, i));
    if (!g) return std::nullopt;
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
  // The tidying rules are identities, but check the written form against the value anyway.
  ca_t back;
  ca_init(back, ctx);
  bool ok = evaluate(back, out, ctx) && ca_check_equal(back, x, ctx) == T_TRUE;
  ca_clear(back, ctx);
  if (!ok) return std::nullopt;
  return out;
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
    auto root = generator_form(e);
    if (!root || root->kind != Kind::sqrt) continue;
    Number y = Inspector::blank(x.context());
    ca_set_qqbar(Inspector::ca(y), CA_EXT_QQBAR(e), ctx);
    y *= x;
    ca_condense_field(Inspector::ca(y), ctx);  // √D gone from y: down to the field of trigonometry
    if (auto f = trig_form(y)) return Form::make(Kind::div, {std::move(*f), std::move(*root)});
  }
  return std::nullopt;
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
  if (ca_is_qq_elem(x, ctx)) return rational_form(CA_FMPQ_NUMREF(x), CA_FMPQ_DENREF(x));
  {
    Fmpq a, b;
    Fmpz d;
    if (quadratic_coordinates(x, ctx, a, b, d)) return quadratic_from_coordinates(a, b, d, rationalize);
  }
  if (auto f = generic_field_form(x, ctx, rationalize)) return *f;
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
    if (degree <= 8) {
      if (auto f = radical_form(v.v, x, ctx)) return *f;
    }
  }
  if (auto f = trig_form(*this)) return *f;
  if (auto f = over_surd_form(*this)) return *f;
  if (algebraic && trig_order(*this) == 0) {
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
