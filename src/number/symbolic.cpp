// Symbolic values: arithmetic of polynomials and fractions over exact coefficients, the
// reduction by the relations of the atoms and of :assume, the cancelling and factoring FLINT
// does for rational coefficients, substitution, and the canonical printed form. The design is
// in symbolic.hpp.
#include "number/symbolic.hpp"

#include <algorithm>
#include <cstring>

#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>

#include "number/calcium_access.hpp"

namespace qc::number {

using sym::Fraction;
using sym::Monomial;
using sym::Poly;
using sym::Term;
using sym::Var;

namespace sym {

bool before(const Monomial& a, const Monomial& b) {
  std::uint32_t da = a.degree(), db = b.degree();
  if (da != db) return da > db;
  // lexicographic on the exponent vectors: the first variable where they differ decides
  std::size_t i = 0;
  for (; i < a.factors.size() && i < b.factors.size(); ++i) {
    if (a.factors[i].first != b.factors[i].first) return a.factors[i].first < b.factors[i].first;
    if (a.factors[i].second != b.factors[i].second) return a.factors[i].second > b.factors[i].second;
  }
  return i < a.factors.size() && i >= b.factors.size();
}

Monomial times(const Monomial& a, const Monomial& b) {
  Monomial out;
  std::size_t i = 0, j = 0;
  while (i < a.factors.size() || j < b.factors.size()) {
    if (j == b.factors.size() || (i < a.factors.size() && a.factors[i].first < b.factors[j].first)) {
      out.factors.push_back(a.factors[i++]);
    } else if (i == a.factors.size() || b.factors[j].first < a.factors[i].first) {
      out.factors.push_back(b.factors[j++]);
    } else {
      out.factors.emplace_back(a.factors[i].first, a.factors[i].second + b.factors[j].second);
      ++i, ++j;
    }
  }
  return out;
}

}  // namespace sym

namespace {

using sym::Before;

// ---- polynomials ----

using Accumulator = std::map<Monomial, Number, Before>;

void accumulate(Accumulator& acc, const Monomial& m, const Number& c) {
  auto it = acc.find(m);
  if (it == acc.end()) {
    if (!c.is_zero()) acc.emplace(m, c);
    return;
  }
  it->second += c;
  if (it->second.is_zero()) acc.erase(it);
}

Poly from_accumulator(Accumulator& acc) {
  Poly p;
  p.terms.reserve(acc.size());
  for (auto& [m, c] : acc) p.terms.push_back(Term{m, std::move(c)});
  return p;
}

Poly constant(const Number& c) {
  Poly p;
  if (!c.is_zero()) p.terms.push_back(Term{Monomial{}, c});
  return p;
}

Poly variable(Context& ctx, Var v) {
  Poly p;
  p.terms.push_back(Term{Monomial{{{v, 1}}}, Number::integer(ctx, 1)});
  return p;
}

Poly add(const Poly& a, const Poly& b, bool subtract) {
  Poly out;
  std::size_t i = 0, j = 0;
  while (i < a.terms.size() || j < b.terms.size()) {
    if (j == b.terms.size() || (i < a.terms.size() && sym::before(a.terms[i].m, b.terms[j].m))) {
      out.terms.push_back(a.terms[i++]);
    } else if (i == a.terms.size() || sym::before(b.terms[j].m, a.terms[i].m)) {
      out.terms.push_back(Term{b.terms[j].m, subtract ? -b.terms[j].c : b.terms[j].c});
      ++j;
    } else {
      Number c = subtract ? a.terms[i].c - b.terms[j].c : a.terms[i].c + b.terms[j].c;
      if (!c.is_zero()) out.terms.push_back(Term{a.terms[i].m, std::move(c)});
      ++i, ++j;
    }
  }
  return out;
}

Poly scale(const Poly& a, const Number& s) {
  Poly out;
  if (s.is_zero()) return out;
  for (const Term& t : a.terms) out.terms.push_back(Term{t.m, t.c * s});
  return out;
}

// The most products of terms one multiplication may form: (a + b + c + d)^30 is about 0.2 s of
// them; past it the work would be seconds or more, so it is an error.
constexpr double k_max_term_products = 1e6;

Poly multiply(const Poly& a, const Poly& b) {
  if (a.is_constant() && !a.is_zero()) return scale(b, a.terms[0].c);
  if (b.is_constant() && !b.is_zero()) return scale(a, b.terms[0].c);
  if (static_cast<double>(a.terms.size()) * static_cast<double>(b.terms.size()) > k_max_term_products)
    throw NumberError("the symbolic result is too large to expand (a product of " + std::to_string(a.terms.size()) +
                      " and " + std::to_string(b.terms.size()) + " terms; the limit is " +
                      std::to_string(static_cast<long>(k_max_term_products)) + " products of terms)");
  Accumulator acc;
  for (const Term& s : a.terms)
    for (const Term& t : b.terms) accumulate(acc, sym::times(s.m, t.m), s.c * t.c);
  return from_accumulator(acc);
}

bool same(const Poly& a, const Poly& b) {
  if (a.terms.size() != b.terms.size()) return false;
  for (std::size_t i = 0; i < a.terms.size(); ++i)
    if (!(a.terms[i].m == b.terms[i].m) || !(a.terms[i].c == b.terms[i].c)) return false;
  return true;
}

bool is_one(const Poly& p) { return p.is_constant() && !p.is_zero() && p.terms[0].c.is_one(); }

// The relations: a square of a variable that has a rule is rewritten by it, until none is left.
// One square of each term a round, like terms merged after each round, so that a high power
// (q₀¹⁰⁰ made before :assume unit q) takes rounds in proportion to its degree, not to 2^degree.
Poly reduce(const Poly& p, const Symbols& symbols) {
  if (!symbols.any_rule) return p;
  auto reducible = [&](const Term& t) -> const VarInfo* {
    for (const auto& [v, e] : t.m.factors)
      if (e >= 2 && symbols.info(v).rule) return &symbols.info(v);
    return nullptr;
  };
  Poly current = p;
  for (;;) {
    bool any =
        std::any_of(current.terms.begin(), current.terms.end(), [&](const Term& t) { return reducible(t) != nullptr; });
    if (!any) return current;
    Accumulator acc;
    for (const Term& t : current.terms) {
      const Poly* rule = nullptr;
      Monomial rest = t.m;
      for (std::size_t i = 0; i < rest.factors.size(); ++i) {
        const auto& [v, e] = rest.factors[i];
        if (e < 2 || !symbols.info(v).rule) continue;
        rule = &*symbols.info(v).rule;
        if (e == 2)
          rest.factors.erase(rest.factors.begin() + static_cast<std::ptrdiff_t>(i));
        else
          rest.factors[i].second -= 2;
        break;
      }
      if (rule == nullptr) {
        accumulate(acc, t.m, t.c);
        continue;
      }
      for (const Term& r : rule->terms) accumulate(acc, sym::times(rest, r.m), t.c * r.c);
    }
    if (static_cast<double>(acc.size()) > k_max_term_products)
      throw NumberError("the symbolic result is too large to reduce (over " +
                        std::to_string(static_cast<long>(k_max_term_products)) + " terms)");
    current = from_accumulator(acc);
  }
}

bool rational_coefficients(const Poly& p, ca_ctx_struct* ctx) {
  for (const Term& t : p.terms)
    if (!t.c.is_exact() || t.c.is_symbolic() || !ca_is_qq_elem(Inspector::ca(t.c), ctx)) return false;
  return true;
}

// ---- FLINT for rational coefficients ----

// The variables of some polynomials, numbered densely for FLINT.
struct Dense {
  std::vector<Var> vars;
  explicit Dense(std::initializer_list<const Poly*> polys) {
    for (const Poly* p : polys)
      for (const Term& t : p->terms)
        for (const auto& f : t.m.factors) vars.push_back(f.first);
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  }
  slong index(Var v) const { return std::lower_bound(vars.begin(), vars.end(), v) - vars.begin(); }
};

struct MpolyCtx {
  fmpz_mpoly_ctx_t v;
  explicit MpolyCtx(slong n) { fmpz_mpoly_ctx_init(v, std::max<slong>(n, 1), ORD_DEGLEX); }
  ~MpolyCtx() { fmpz_mpoly_ctx_clear(v); }
  MpolyCtx(const MpolyCtx&) = delete;
  MpolyCtx& operator=(const MpolyCtx&) = delete;
};

// scale · p as an integer polynomial, where scale clears p's denominators (its lcm).
void to_mpoly(fmpz_mpoly_t out, const Poly& p, const Dense& d, const fmpz_t scale, ca_ctx_struct* cctx,
              const fmpz_mpoly_ctx_t ctx) {
  std::vector<ulong> exp(std::max<std::size_t>(d.vars.size(), 1), 0);
  Fmpz c;
  for (const Term& t : p.terms) {
    std::fill(exp.begin(), exp.end(), 0);
    for (const auto& [v, e] : t.m.factors) exp[static_cast<std::size_t>(d.index(v))] = e;
    const fmpq* q = CA_FMPQ(Inspector::ca(t.c));
    fmpz_divexact(c.v, scale, fmpq_denref(q));
    fmpz_mul(c.v, c.v, fmpq_numref(q));
    fmpz_mpoly_push_term_fmpz_ui(out, c.v, exp.data(), ctx);
  }
  fmpz_mpoly_sort_terms(out, ctx);
  fmpz_mpoly_combine_like_terms(out, ctx);
  (void)cctx;
}

void denominator_lcm(fmpz_t out, const Poly& p) {
  fmpz_one(out);
  for (const Term& t : p.terms) fmpz_lcm(out, out, fmpq_denref(CA_FMPQ(Inspector::ca(t.c))));
}

Poly from_mpoly(Context& cx, const fmpz_mpoly_t a, const Dense& d, const fmpz_mpoly_ctx_t ctx) {
  Accumulator acc;
  std::vector<ulong> exp(std::max<std::size_t>(d.vars.size(), 1), 0);
  Fmpz c;
  for (slong i = 0; i < fmpz_mpoly_length(a, ctx); ++i) {
    fmpz_mpoly_get_term_coeff_fmpz(c.v, a, i, ctx);
    fmpz_mpoly_get_term_exp_ui(exp.data(), a, i, ctx);
    Monomial m;
    for (std::size_t k = 0; k < d.vars.size(); ++k)
      if (exp[k] != 0) m.factors.emplace_back(d.vars[k], static_cast<std::uint32_t>(exp[k]));
    Number n = Inspector::blank(cx);
    ca_set_fmpz(Inspector::ca(n), c.v, raw(cx));
    accumulate(acc, m, n);
  }
  return from_accumulator(acc);
}

// num/den with their common factor cancelled (Calcium's fmpz_mpoly_q keeps a rational function
// over Q in lowest terms).
void cancel_rational(Context& cx, Fraction& f) {
  ca_ctx_struct* cctx = raw(cx);
  Dense d({&f.num, &f.den});
  MpolyCtx ctx(static_cast<slong>(d.vars.size()));
  fmpz_mpoly_q_t q;
  fmpz_mpoly_q_init(q, ctx.v);
  fmpz_mpoly_zero(fmpz_mpoly_q_denref(q), ctx.v);  // init makes it 1
  Fmpz ln, ld;
  denominator_lcm(ln.v, f.num);
  denominator_lcm(ld.v, f.den);
  // (N/ln) / (D/ld) = (N·ld) / (D·ln)
  Fmpz sn, sd;
  fmpz_set(sn.v, ln.v);
  fmpz_set(sd.v, ld.v);
  to_mpoly(fmpz_mpoly_q_numref(q), f.num, d, sn.v, cctx, ctx.v);
  to_mpoly(fmpz_mpoly_q_denref(q), f.den, d, sd.v, cctx, ctx.v);
  fmpz_mpoly_scalar_mul_fmpz(fmpz_mpoly_q_numref(q), fmpz_mpoly_q_numref(q), ld.v, ctx.v);
  fmpz_mpoly_scalar_mul_fmpz(fmpz_mpoly_q_denref(q), fmpz_mpoly_q_denref(q), ln.v, ctx.v);
  fmpz_mpoly_q_canonicalise(q, ctx.v);
  f.num = from_mpoly(cx, fmpz_mpoly_q_numref(q), d, ctx.v);
  f.den = from_mpoly(cx, fmpz_mpoly_q_denref(q), d, ctx.v);
  fmpz_mpoly_q_clear(q, ctx.v);
}

std::vector<std::pair<Poly, long>> factor_rational(Context& cx, const Poly& p, Number& content) {
  std::vector<std::pair<Poly, long>> out;
  Dense d({&p});
  MpolyCtx ctx(static_cast<slong>(d.vars.size()));
  Fmpz l;
  denominator_lcm(l.v, p);
  fmpz_mpoly_t a;
  fmpz_mpoly_init(a, ctx.v);
  to_mpoly(a, p, d, l.v, raw(cx), ctx.v);
  fmpz_mpoly_factor_t f;
  fmpz_mpoly_factor_init(f, ctx.v);
  if (fmpz_mpoly_factor(f, a, ctx.v)) {
    Fmpq c;
    fmpq_set_fmpz_frac(c.v, f->constant, l.v);
    content = Inspector::blank(cx);
    ca_set_fmpq(Inspector::ca(content), c.v, raw(cx));
    for (slong i = 0; i < f->num; ++i) out.emplace_back(from_mpoly(cx, f->poly + i, d, ctx.v), fmpz_get_si(f->exp + i));
  }
  fmpz_mpoly_factor_clear(f, ctx.v);
  fmpz_mpoly_clear(a, ctx.v);
  return out;
}

Symbols& symbols_of(Context& ctx) { return ctx.symbols(); }

}  // namespace

// ---- Number ⇄ Symbolic ----

Number SymbolicAccess::make(Context& ctx, Symbolic* s) {
  Number n;
  n.ctx_ = &ctx;
  n.kind_ = Number::Kind::symbolic;
  std::memcpy(n.storage_, &s, sizeof s);
  return n;
}

void SymbolicAccess::release(Number& x) {
  Symbolic* s;
  std::memcpy(&s, x.storage_, sizeof s);
  if (--s->refs == 0) delete s;
}

Fraction as_fraction(const Number& x) {
  if (x.is_symbolic()) return SymbolicAccess::get(x).value;
  if (!x.is_exact())
    throw SymbolicError("needs exact numbers beside symbols: " + x.decimal(6) + " is approximate");
  Fraction f;
  f.num = constant(x);
  f.den = constant(x.one());
  return f;
}

Number from_fraction(Context& ctx, Fraction f) {
  const Symbols& s = symbols_of(ctx);
  f.num = reduce(f.num, s);
  f.den = reduce(f.den, s);
  if (f.den.is_zero()) throw NumberError("division by zero (the divisor is 0 as a polynomial)");
  if (f.num.is_zero()) return Number::integer(ctx, 0);
  if (!f.den.is_constant()) {
    ca_ctx_struct* c = raw(ctx);
    if (rational_coefficients(f.num, c) && rational_coefficients(f.den, c)) {
      cancel_rational(ctx, f);
      f.num = reduce(f.num, s);
      f.den = reduce(f.den, s);
    }
    // the denominator's leading coefficient 1 (rational: positive, as the cancelling left it)
    const Number& lead = f.den.terms[0].c;
    if (!lead.is_rational() || lead.sign() < 0) {
      Number inv = lead.one() / lead;
      f.num = scale(f.num, inv);
      f.den = scale(f.den, inv);
    }
  }
  if (f.den.is_constant()) {
    if (!is_one(f.den)) f.num = scale(f.num, f.den.terms[0].c.one() / f.den.terms[0].c);
    f.den = constant(Number::integer(ctx, 1));
    if (f.num.is_constant()) return f.num.is_zero() ? Number::integer(ctx, 0) : f.num.terms[0].c;
  }
  auto* out = new Symbolic;
  out->value = std::move(f);
  return SymbolicAccess::make(ctx, out);
}

Number Number::symbol(Context& ctx, std::string_view name_in, std::string_view subscript_in) {
  Symbols& s = symbols_of(ctx);
  // a name typed with subscripts, sym v₁, is the symbol v with the subscript 1: the component v₁
  // of sym v : vector
  std::string name(name_in), subscript;
  static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  for (bool found = true; found;) {
    found = false;
    for (int d = 0; d < 10 && !found; ++d) {
      std::string_view g = digits[d];
      if (name.size() > g.size() && std::string_view(name).ends_with(g)) {
        name.erase(name.size() - g.size());
        subscript.insert(subscript.begin(), static_cast<char>('0' + d));
        found = true;
      }
    }
  }
  subscript += subscript_in;
  std::string key = name + '\x01' + subscript;
  auto it = s.by_name.find(key);
  Var v;
  if (it != s.by_name.end()) {
    v = it->second;
  } else {
    v = static_cast<Var>(s.declared.size());
    VarInfo info;
    info.name = name;
    info.subscript = subscript;
    s.declared.push_back(std::move(info));
    s.by_name.emplace(key, v);
  }
  Fraction f;
  f.num = variable(ctx, v);
  f.den = constant(Number::integer(ctx, 1));
  auto* out = new Symbolic;
  out->value = std::move(f);
  return SymbolicAccess::make(ctx, out);
}

namespace {

Number var_number(Context& ctx, Var v) {
  Fraction f;
  f.num = variable(ctx, v);
  f.den = constant(Number::integer(ctx, 1));
  auto* out = new Symbolic;
  out->value = std::move(f);
  return SymbolicAccess::make(ctx, out);
}

// The symbol x is, when it is one declared symbol.
bool single_symbol(const Number& x, Var& v) {
  if (!x.is_symbolic()) return false;
  const Fraction& f = SymbolicAccess::get(x).value;
  if (!is_one(f.den) || f.num.terms.size() != 1) return false;
  const Term& t = f.num.terms[0];
  if (t.m.factors.size() != 1 || t.m.factors[0].second != 1 || !t.c.is_one()) return false;
  v = t.m.factors[0].first;
  return v < k_atom_base;
}

std::string subscript_glyphs(const std::string& digits) {
  static const char* glyphs[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (char c : digits) out += (c >= '0' && c <= '9') ? glyphs[c - '0'] : std::string(1, c);
  return out;
}

void collect_vars(const Fraction& f, const Symbols& s, std::vector<Var>& out);

void collect_poly(const Poly& p, const Symbols& s, std::vector<Var>& out) {
  for (const Term& t : p.terms)
    for (const auto& fv : t.m.factors) {
      if (std::find(out.begin(), out.end(), fv.first) != out.end()) continue;
      out.push_back(fv.first);
      if (fv.first >= k_atom_base) collect_vars(*s.info(fv.first).arg, s, out);
    }
}

void collect_vars(const Fraction& f, const Symbols& s, std::vector<Var>& out) {
  collect_poly(f.num, s, out);
  collect_poly(f.den, s, out);
}

std::string declared_name(const VarInfo& v) { return v.name + subscript_glyphs(v.subscript); }

}  // namespace

void needs_numbers(const Number& x) {
  const Symbols& s = symbols_of(x.context());
  std::vector<Var> vars;
  collect_vars(SymbolicAccess::get(x).value, s, vars);
  std::sort(vars.begin(), vars.end());
  std::string name = vars.empty() ? "?" : declared_name(s.info(vars[0]));
  throw SymbolicError("needs numbers: " + name + " is a symbol");
}

// ---- arithmetic ----

Number symbolic_add(const Number& a, const Number& b, bool subtract) {
  Fraction x = as_fraction(a), y = as_fraction(b);
  Context& ctx = a.context();
  Fraction r;
  if (same(x.den, y.den)) {
    r.num = add(x.num, y.num, subtract);
    r.den = std::move(x.den);
  } else {
    r.num = add(multiply(x.num, y.den), multiply(y.num, x.den), subtract);
    r.den = multiply(x.den, y.den);
  }
  return from_fraction(ctx, std::move(r));
}

Number symbolic_neg(const Number& a) {
  Fraction x = as_fraction(a);
  x.num = scale(x.num, Number::integer(a.context(), -1));
  return from_fraction(a.context(), std::move(x));
}

Number symbolic_mul(const Number& a, const Number& b) {
  Fraction x = as_fraction(a), y = as_fraction(b);
  Fraction r;
  r.num = multiply(x.num, y.num);
  r.den = multiply(x.den, y.den);
  return from_fraction(a.context(), std::move(r));
}

Number symbolic_div(const Number& a, const Number& b) {
  Fraction x = as_fraction(a), y = as_fraction(b);
  Fraction r;
  r.num = multiply(x.num, y.den);
  r.den = multiply(x.den, y.num);
  return from_fraction(a.context(), std::move(r));
}

bool symbolic_equal(const Number& a, const Number& b) {
  if (!a.is_exact() || !b.is_exact()) return false;
  return symbolic_add(a, b, true).is_zero();
}

Number symbolic_pow(const Number& x, long n) {
  constexpr long k_max = 1000;
  if (n > k_max || n < -k_max)
    throw NumberError("exponent " + std::to_string(n) + " is past the limit of " + std::to_string(k_max) +
                      " for a power of a symbolic value");
  if (n < 0) return x.one() / symbolic_pow(x, -n);
  Number result = x.one(), base = x;
  for (unsigned long m = static_cast<unsigned long>(n); m != 0; m >>= 1) {
    if (m & 1UL) result *= base;
    if (m > 1) base *= base;
  }
  return result;
}

namespace {

// The atom of `kind` with this argument, made (with its partner and relation) when it is new.
Var atom(Context& ctx, VarKind kind, const Fraction& arg) {
  Symbols& s = symbols_of(ctx);
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const VarInfo& a = s.atoms[i];
    if (a.kind == kind && same(a.arg->num, arg.num) && same(a.arg->den, arg.den))
      return k_atom_base + static_cast<Var>(i);
  }
  auto shared = std::make_shared<const Fraction>(arg);
  if (kind == VarKind::sqrt) {
    // r² = arg: arg is a polynomial here (a fraction's root is the quotient of two roots)
    VarInfo r;
    r.kind = VarKind::sqrt;
    r.arg = shared;
    r.rule = arg.num;
    s.atoms.push_back(std::move(r));
    s.any_rule = true;
    return k_atom_base + static_cast<Var>(s.atoms.size() - 1);
  }
  // cos X and sin X together: cos² X = 1 − sin² X
  Var c = k_atom_base + static_cast<Var>(s.atoms.size());
  Var sn = c + 1;
  VarInfo ci, si;
  ci.kind = VarKind::cos;
  si.kind = VarKind::sin;
  ci.arg = si.arg = shared;
  Poly one = constant(Number::integer(ctx, 1));
  Poly sine;
  sine.terms.push_back(Term{Monomial{{{sn, 2}}}, Number::integer(ctx, 1)});
  ci.rule = add(one, sine, true);
  s.atoms.push_back(std::move(ci));
  s.atoms.push_back(std::move(si));
  s.any_rule = true;
  return kind == VarKind::cos ? c : sn;
}

}  // namespace

Number symbolic_sqrt(const Number& x) {
  Context& ctx = x.context();
  Fraction f = as_fraction(x);
  auto root = [&](const Poly& p) -> Number {
    if (p.is_constant()) return sqrt(p.terms[0].c);
    Fraction a;
    a.num = p;
    a.den = constant(Number::integer(ctx, 1));
    return var_number(ctx, atom(ctx, VarKind::sqrt, a));
  };
  if (is_one(f.den)) return root(f.num);
  return root(f.num) / root(f.den);
}

Number symbolic_trig(const Number& x, bool sine) {
  Context& ctx = x.context();
  return var_number(ctx, atom(ctx, sine ? VarKind::sin : VarKind::cos, as_fraction(x)));
}

// ---- substitution, coefficients, relations ----

namespace {

Number evaluate(Context& ctx, const Fraction& f, const std::map<Var, Number>& values);

Number value_of(Context& ctx, Var v, const std::map<Var, Number>& values, std::map<Var, Number>& cache) {
  if (auto it = values.find(v); it != values.end()) return it->second;
  if (auto it = cache.find(v); it != cache.end()) return it->second;
  Number out;
  const VarInfo& info = symbols_of(ctx).info(v);
  if (v < k_atom_base) {
    out = var_number(ctx, v);
  } else {
    Number arg = evaluate(ctx, *info.arg, values);
    out = info.kind == VarKind::sqrt ? sqrt(arg) : info.kind == VarKind::cos ? cos(arg) : sin(arg);
  }
  cache.emplace(v, out);
  return out;
}

Number evaluate_poly(Context& ctx, const Poly& p, const std::map<Var, Number>& values, std::map<Var, Number>& cache) {
  Number sum = Number::integer(ctx, 0);
  for (const Term& t : p.terms) {
    Number term = t.c;
    for (const auto& [v, e] : t.m.factors) term *= pow(value_of(ctx, v, values, cache), static_cast<long>(e));
    sum += term;
  }
  return sum;
}

Number evaluate(Context& ctx, const Fraction& f, const std::map<Var, Number>& values) {
  std::map<Var, Number> cache;
  Number num = evaluate_poly(ctx, f.num, values, cache);
  if (is_one(f.den)) return num;
  Number den = evaluate_poly(ctx, f.den, values, cache);
  if (den.is_zero()) throw NumberError("division by zero (the denominator is 0 at these values)");
  return num / den;
}

}  // namespace

Number substitute(const Number& x, const std::vector<std::pair<Number, Number>>& bindings) {
  if (!x.is_symbolic()) return x;
  Context& ctx = x.context();
  std::map<Var, Number> values;
  for (const auto& [s, v] : bindings) {
    Var var;
    if (!single_symbol(s, var)) throw NumberError("subs: a binding names a symbol, such as a in subs(e, a, 1/2)");
    values.insert_or_assign(var, v);
  }
  return evaluate(ctx, SymbolicAccess::get(x).value, values);
}

Number coefficient(const Number& x, const Number& symbol, long power) {
  Var v;
  if (!single_symbol(symbol, v)) throw NumberError("coeff: the second argument must be a symbol");
  if (power < 0) throw NumberError("coeff: the power must be 0 or more");
  Context& ctx = symbol.context();
  Fraction f = as_fraction(x);
  for (const Term& t : f.den.terms)
    if (t.m.exponent(v) != 0) throw NumberError("coeff: the denominator depends on the symbol");
  Accumulator acc;
  for (const Term& t : f.num.terms) {
    if (t.m.exponent(v) != static_cast<std::uint32_t>(power)) continue;
    Monomial rest;
    for (const auto& fv : t.m.factors)
      if (fv.first != v) rest.factors.push_back(fv);
    accumulate(acc, rest, t.c);
  }
  Fraction r;
  r.num = from_accumulator(acc);
  r.den = f.den;
  return from_fraction(ctx, std::move(r));
}

Number expanded(const Number& x) {
  if (!x.is_symbolic()) return x;
  auto* out = new Symbolic;
  out->value = SymbolicAccess::get(x).value;
  out->expanded = true;
  return SymbolicAccess::make(x.context(), out);
}

Number factored(const Number& x) {
  if (!x.is_symbolic()) return x;
  Context& ctx = x.context();
  const Fraction& f = SymbolicAccess::get(x).value;
  ca_ctx_struct* c = raw(ctx);
  if (!rational_coefficients(f.num, c) || !rational_coefficients(f.den, c))
    throw NumberError("factor works over the rationals; this value has irrational coefficients");
  sym::Factored result;
  Number cn = x.one(), cd = x.one();
  result.num = factor_rational(ctx, f.num, cn);
  if (!is_one(f.den)) result.den = factor_rational(ctx, f.den, cd);
  result.content = cn / cd;
  auto* out = new Symbolic;
  out->value = f;
  out->factored = std::move(result);
  return SymbolicAccess::make(ctx, out);
}

std::vector<std::string> symbol_names(const Number& x) {
  std::vector<std::string> names;
  if (!x.is_symbolic()) return names;
  const Symbols& s = symbols_of(x.context());
  std::vector<Var> vars;
  collect_vars(SymbolicAccess::get(x).value, s, vars);
  std::sort(vars.begin(), vars.end());
  for (Var v : vars)
    if (v < k_atom_base) names.push_back(declared_name(s.info(v)));
  return names;
}

bool assume_unit(Context& ctx, const std::vector<Number>& symbols) {
  std::vector<Var> vars;
  for (const Number& n : symbols) {
    Var v;
    if (!single_symbol(n, v) || std::find(vars.begin(), vars.end(), v) != vars.end()) return false;
    if (symbols_of(ctx).info(v).rule) return false;
    vars.push_back(v);
  }
  if (vars.empty()) return false;
  // x₀² = 1 − x₁² − … − xₙ²
  Accumulator acc;
  accumulate(acc, Monomial{}, Number::integer(ctx, 1));
  for (std::size_t i = 1; i < vars.size(); ++i) accumulate(acc, Monomial{{{vars[i], 2}}}, Number::integer(ctx, -1));
  Symbols& s = symbols_of(ctx);
  VarInfo& first = s.info(vars[0]);
  first.rule = from_accumulator(acc);
  first.assumed = true;
  s.any_rule = true;
  return true;
}

void clear_assumptions(Context& ctx) {
  Symbols& s = symbols_of(ctx);
  for (VarInfo& v : s.declared)
    if (v.assumed) {
      v.rule.reset();
      v.assumed = false;
    }
}

// ---- the printed form ----

namespace {

using Kind = Form::Kind;

Form negate_form(Form f) {
  if (f.kind == Kind::neg) return std::move(f.args[0]);
  return Form::make(Kind::neg, {std::move(f)});
}

class FormBuilder {
 public:
  FormBuilder(Context& ctx, int digits, bool rationalize)
      : ctx_(ctx), s_(symbols_of(ctx)), digits_(digits), rationalize_(rationalize) {}
  // vector symbols' components written by the vector's name: v₁ as v
  bool vector_names = false;

  Form fraction(const Fraction& f, bool expanded) {
    Form num = poly(f.num, expanded);
    if (is_one(f.den)) return num;
    Form den = poly(f.den, expanded);
    bool negative = num.kind == Kind::neg;
    if (negative) {
      Form inner = std::move(num.args[0]);  // not moved into its own parent directly
      num = std::move(inner);
    }
    Form q = Form::make(Kind::div, {std::move(num), std::move(den)});
    return negative ? negate_form(std::move(q)) : q;
  }

  Form factored(const sym::Factored& f) {
    auto product = [&](const std::vector<std::pair<Poly, long>>& fs) {
      std::vector<Form> parts;
      for (const auto& [p, e] : fs) {
        Form b = poly(p, true);
        if (e > 1) b = Form::make(Kind::pow, {std::move(b), Form::integer(std::to_string(e))});
        parts.push_back(std::move(b));
      }
      return parts;
    };
    std::vector<Form> num = product(f.num), den = product(f.den);
    bool negative = f.content.sign() < 0;
    Number c = negative ? -f.content : f.content;
    Form cf = c.form(digits_, rationalize_);
    Form numerator;
    if (cf.kind == Kind::div) {
      // p/q · factors: p · factors over q · den
      if (!(cf.args[0].kind == Kind::integer && cf.args[0].text == "1")) num.insert(num.begin(), cf.args[0]);
      den.insert(den.begin(), cf.args[1]);
    } else if (!c.is_one()) {
      num.insert(num.begin(), cf);
    }
    numerator = num.empty()       ? Form::integer("1")
                : num.size() == 1 ? std::move(num[0])
                                  : Form::make(Kind::mul, std::move(num));
    Form out = numerator;
    if (!den.empty()) {
      Form d = den.size() == 1 ? std::move(den[0]) : Form::make(Kind::mul, std::move(den));
      out = Form::make(Kind::div, {std::move(numerator), std::move(d)});
    }
    return negative ? negate_form(std::move(out)) : out;
  }

  // A polynomial: terms in order, the first positive term in front, a common rational factor of
  // two or more terms written once before parentheses (1 − 2(q₂² + q₃²), 2(v₂u₃ − v₃u₂)); where
  // atoms (cos, sin, √) appear, the terms of one monomial in the declared symbols are gathered
  // with a coefficient in the atoms: (1 − 2sin(θ/2)²) x.
  //
  // Which symbols are gathered: the ones declared last that are of degree at most 1 in every
  // term (x, y, z of R(q, [x, y, z]), with coefficients in q: (1 − 2(q₂² + q₃²)) x + …), taken
  // while there are other symbols or atoms left for the coefficients.
  Form poly(const Poly& p, bool expanded) {
    if (p.is_zero()) return Form::integer("0");
    bool atoms = false;
    std::vector<Var> declared;
    for (const Term& t : p.terms)
      for (const auto& fv : t.m.factors) {
        if (fv.first >= k_atom_base) atoms = true;
        else if (std::find(declared.begin(), declared.end(), fv.first) == declared.end()) declared.push_back(fv.first);
      }
    std::sort(declared.rbegin(), declared.rend());
    // the longest run of the last-declared symbols, each of degree at most 1 in every term, in
    // which every term has the same degree
    std::vector<Var> linear, run;
    for (Var v : declared) {
      bool ok = std::all_of(p.terms.begin(), p.terms.end(), [&](const Term& t) { return t.m.exponent(v) <= 1; });
      if (!ok) break;
      run.push_back(v);
      auto degree = [&](const Term& t) {
        std::uint32_t d = 0;
        for (Var w : run) d += t.m.exponent(w);
        return d;
      };
      std::uint32_t d0 = degree(p.terms[0]);
      if (d0 >= 1 && std::all_of(p.terms.begin(), p.terms.end(), [&](const Term& t) { return degree(t) == d0; }))
        linear = run;
    }
    if (linear.size() == declared.size() && !atoms) return sum(p, expanded);  // nothing left to be a coefficient
    if (linear.empty()) {
      if (!atoms) return sum(p, expanded);
      linear = declared;
    }
    return gathered(p, expanded, linear);
  }

 private:
  struct Signed {
    bool negative;
    Form magnitude;
  };

  Form sum(const Poly& p, bool expanded) {
    if (!expanded && p.terms.size() >= 2) {
      if (auto f = with_content(p)) return *f;
    }
    std::vector<Signed> terms;
    for (const Term& t : p.terms) terms.push_back(term(t.c, t.m));
    return join(std::move(terms));
  }

  // The terms in the `outer` symbols, each with a coefficient polynomial in the others.
  Form gathered(const Poly& p, bool expanded, const std::vector<Var>& outer) {
    std::map<Monomial, Accumulator, Before> groups;
    for (const Term& t : p.terms) {
      Monomial declared, atoms;
      for (const auto& fv : t.m.factors)
        (std::find(outer.begin(), outer.end(), fv.first) != outer.end() ? declared : atoms).factors.push_back(fv);
      accumulate(groups[declared], atoms, t.c);
    }
    std::vector<Signed> terms;
    for (auto& [declared, acc] : groups) {
      Poly coefficient = from_accumulator(acc);
      if (coefficient.terms.size() == 1) {
        const Term& t = coefficient.terms[0];
        terms.push_back(term(t.c, t.m, &declared));  // the atoms first, as a coefficient: 2cos(θ/2) sin(θ/2) x
        continue;
      }
      Form c = sum(coefficient, expanded);
      if (declared.empty()) {
        bool negative = c.kind == Kind::neg;
        terms.push_back(Signed{negative, negative ? std::move(c.args[0]) : std::move(c)});
        continue;
      }
      bool negative = c.kind == Kind::neg;
      if (negative) {
        Form inner = std::move(c.args[0]);
        c = std::move(inner);
      }
      std::vector<Form> factors;
      if (c.kind == Kind::mul)
        factors = std::move(c.args);  // 2(q₁q₂ − q₀q₃) y, not (2(q₁q₂ − q₀q₃)) y
      else
        factors.push_back(std::move(c));
      monomial(declared, factors);
      terms.push_back(Signed{negative, Form::make(Kind::mul, std::move(factors))});
    }
    return join(std::move(terms));
  }

  // c · rest with c the common rational factor of the nonconstant terms, when there are two or
  // more and c is not ±1; a constant term goes in front: 1 − 2(q₂² + q₃²).
  std::optional<Form> with_content(const Poly& p) {
    ca_ctx_struct* cc = raw(ctx_);
    std::vector<const Term*> rest;
    const Term* constant_term = nullptr;
    for (const Term& t : p.terms) {
      if (t.m.empty())
        constant_term = &t;
      else
        rest.push_back(&t);
    }
    if (rest.size() < 2) return std::nullopt;
    Fmpz g, l;
    bool all_negative = true;
    for (const Term* t : rest) {
      if (t->c.is_symbolic() || !t->c.is_exact() || !ca_is_qq_elem(Inspector::ca(t->c), cc)) return std::nullopt;
      const fmpq* q = CA_FMPQ(Inspector::ca(t->c));
      fmpz_gcd(g.v, g.v, fmpq_numref(q));
      if (fmpz_is_zero(l.v)) fmpz_one(l.v);
      fmpz_lcm(l.v, l.v, fmpq_denref(q));
      all_negative = all_negative && fmpz_sgn(fmpq_numref(q)) < 0;
    }
    if (fmpz_is_one(g.v) && fmpz_is_one(l.v)) return std::nullopt;
    Fmpq content;
    fmpq_set_fmpz_frac(content.v, g.v, l.v);
    if (all_negative) fmpq_neg(content.v, content.v);
    Number c = Inspector::blank(ctx_);
    ca_set_fmpq(Inspector::ca(c), content.v, cc);
    Number inverse = c.one() / c;
    std::vector<Signed> inner;
    for (const Term* t : rest) inner.push_back(term(t->c * inverse, t->m));
    Form body = join(std::move(inner));
    // |c| · body, written g(body) or (body)/l or g(body)/l
    Form scaled = body;
    if (!fmpz_is_one(g.v)) scaled = Form::make(Kind::mul, {Form::integer(fmpz_to_string(g.v)), std::move(body)});
    if (!fmpz_is_one(l.v)) scaled = Form::make(Kind::div, {std::move(scaled), Form::integer(fmpz_to_string(l.v))});
    if (constant_term == nullptr) return all_negative ? negate_form(std::move(scaled)) : scaled;
    Signed k = term(constant_term->c, constant_term->m);
    Form first = k.negative ? negate_form(std::move(k.magnitude)) : std::move(k.magnitude);
    return Form::make(Kind::add, {std::move(first), all_negative ? negate_form(std::move(scaled)) : std::move(scaled)});
  }

  // The terms as a sum, the first positive one in front when the leading one is negative.
  Form join(std::vector<Signed> terms) {
    if (!terms.empty() && terms[0].negative) {
      auto positive = std::find_if(terms.begin(), terms.end(), [](const Signed& t) { return !t.negative; });
      if (positive != terms.end()) std::rotate(terms.begin(), positive, positive + 1);
    }
    if (terms.size() == 1)
      return terms[0].negative ? negate_form(std::move(terms[0].magnitude)) : std::move(terms[0].magnitude);
    std::vector<Form> args;
    for (Signed& t : terms) args.push_back(t.negative ? negate_form(std::move(t.magnitude)) : std::move(t.magnitude));
    return Form::make(Kind::add, std::move(args));
  }

  void monomial(const Monomial& m, std::vector<Form>& factors) {
    for (const auto& [v, e] : m.factors) {
      Form b = variable(v);
      if (e > 1) b = Form::make(Kind::pow, {std::move(b), Form::integer(std::to_string(e))});
      factors.push_back(std::move(b));
    }
  }

  Signed term(const Number& c, const Monomial& m, const Monomial* then = nullptr) {
    std::vector<Form> factors;
    monomial(m, factors);
    if (then != nullptr) monomial(*then, factors);
    bool negative = c.sign() < 0;
    Number a = negative ? -c : c;
    if (factors.empty()) return Signed{negative, a.form(digits_, rationalize_)};
    Form cf = a.form(digits_, rationalize_);
    Form body = factors.size() == 1 ? factors[0] : Form::make(Kind::mul, factors);
    if (a.is_one()) return Signed{negative, std::move(body)};
    if (cf.kind == Kind::div) {
      // p/q · m as p m / q: a/2, 3a b/2, sin(θ/2)/√2
      std::vector<Form> top;
      if (!(cf.args[0].kind == Kind::integer && cf.args[0].text == "1")) top.push_back(cf.args[0]);
      for (Form& f : factors) top.push_back(std::move(f));
      Form t = top.size() == 1 ? std::move(top[0]) : Form::make(Kind::mul, std::move(top));
      return Signed{negative, Form::make(Kind::div, {std::move(t), cf.args[1]})};
    }
    if (cf.kind == Kind::mul)  // 2√2 a, not (2√2) a
      factors.insert(factors.begin(), cf.args.begin(), cf.args.end());
    else
      factors.insert(factors.begin(), std::move(cf));
    return Signed{negative, Form::make(Kind::mul, std::move(factors))};
  }

  Form variable(Var v) {
    const VarInfo& info = s_.info(v);
    switch (info.kind) {
      case VarKind::declared: {
        Form f{Kind::symbol, info.name, {}, false};
        if (!info.subscript.empty() && !vector_names) f.args.push_back(Form::integer(info.subscript));
        return f;
      }
      case VarKind::sqrt: return Form::make(Kind::sqrt, {fraction(*info.arg, false)});
      case VarKind::cos: return Form::make(Kind::cos, {fraction(*info.arg, false)});
      case VarKind::sin: return Form::make(Kind::sin, {fraction(*info.arg, false)});
    }
    return Form::integer("0");
  }

  Context& ctx_;
  const Symbols& s_;
  int digits_;
  bool rationalize_;
};

}  // namespace

namespace {

// For the declared symbol v₁ of a vector v (v₂ and v₃ declared, and no v₀: not a quaternion's
// vector part), v₂ or v₃; else nothing.
std::optional<Var> component(const Symbols& s, Var v, int index) {
  const VarInfo& info = s.info(v);
  if (v >= k_atom_base || info.subscript != "1") return std::nullopt;
  auto id = [&](const char* sub) -> std::optional<Var> {
    auto it = s.by_name.find(info.name + '\x01' + sub);
    if (it == s.by_name.end()) return std::nullopt;
    return it->second;
  };
  if (id("0")) return std::nullopt;
  return id(index == 2 ? "2" : "3");
}

// p with each vector component v₁ renamed to its v₂ or v₃; false when a symbol of p is neither
// a scalar symbol nor a vector's first component, or a term is not of degree 1 in them.
bool shifted(const Poly& p, const Symbols& s, int index, bool linear, Poly& out) {
  Accumulator acc;
  for (const Term& t : p.terms) {
    Monomial m;
    int degree = 0;
    for (const auto& [v, e] : t.m.factors) {
      if (v >= k_atom_base) return false;
      const VarInfo& info = s.info(v);
      if (info.subscript.empty()) {
        m.factors.emplace_back(v, e);
        continue;
      }
      auto w = component(s, v, index);
      if (!w) return false;
      degree += static_cast<int>(e);
      m.factors.emplace_back(*w, e);
    }
    if (linear && degree != 1) return false;
    if (!linear && degree != 0) return false;
    std::sort(m.factors.begin(), m.factors.end());
    accumulate(acc, m, t.c);
  }
  out = from_accumulator(acc);
  return true;
}

}  // namespace

std::optional<Form> vector_form(const Number& x, const Number& y, const Number& z, int digits, bool rationalize) {
  if (!x.is_symbolic() || !y.is_symbolic() || !z.is_symbolic()) return std::nullopt;
  const Symbolic &sx = SymbolicAccess::get(x), &sy = SymbolicAccess::get(y), &sz = SymbolicAccess::get(z);
  if (sx.expanded || sy.expanded || sz.expanded || sx.factored || sy.factored || sz.factored) return std::nullopt;
  const Symbols& s = symbols_of(x.context());
  const Fraction& f = sx.value;
  // the denominator, if any, is a scalar expression shared by all three
  Poly n2, n3, d;
  if (!shifted(f.num, s, 2, true, n2) || !shifted(f.num, s, 3, true, n3)) return std::nullopt;
  if (!is_one(f.den) && !shifted(f.den, s, 2, false, d)) return std::nullopt;
  if (!same(n2, sy.value.num) || !same(n3, sz.value.num) || !same(f.den, sy.value.den) || !same(f.den, sz.value.den))
    return std::nullopt;
  FormBuilder b(x.context(), digits, rationalize);
  b.vector_names = true;
  return b.fraction(f, false);
}

Form symbolic_form(const Number& x, int digits, bool rationalize) {
  const Symbolic& s = SymbolicAccess::get(x);
  FormBuilder b(x.context(), digits, rationalize);
  if (s.factored) return b.factored(*s.factored);
  return b.fraction(s.value, s.expanded);
}

}  // namespace qc::number
