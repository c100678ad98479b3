// Number: construction, arithmetic, comparison and the elementary functions over Calcium (exact)
// and Arb (balls).
//
// Exact trigonometry: sin and cos of p·π/q are elements of one field Q(cos(π/N)) (N = q for even
// q, 2q for odd q), computed as Chebyshev values T_k(cos(π/N)). So a rotation's cos θ/2 and
// sin θ/2 share one generator, and arithmetic on them is arithmetic in one number field; values of
// two such fields are rewritten in the field of the least common multiple when its degree is
// within the budget. Fields of degree 2 or less (the document's angles: cos(π/4) = 1/√2) stay the
// quadratic fields qqbar gives, as before. The inverse functions recognise rational multiples of
// π through qqbar_asin_pi and friends, or in a field of exact trigonometry by a candidate from
// the ball, checked exactly.
//
// The budget (Limits::max_degree) is decided before each exact operation from its operands: the
// product of the degrees of the generators of the field the result would live in. Past it the
// operation is done in balls from the exact operands. A transcendental function of an exact
// argument raises the precision until the result has the working precision (Ziv's strategy), so a
// huge argument such as sin(10^100) is as accurate as sin(1).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

#include <flint/ulong_extras.h>

#include "number/calcium_access.hpp"
#include "number/symbolic.hpp"

static_assert(sizeof(ca_struct) <= 48, "Number's opaque storage must hold a ca_struct");
static_assert(sizeof(arb_struct) <= 48, "Number's opaque storage must hold an arb_struct");

namespace qc::number {

// The fields Q(cos(π/N)) of exact trigonometry, each by its generator cos(π/N) as a ca_t.
struct TrigFields {
  explicit TrigFields(ca_ctx_struct* c) : ctx(c) {}
  ~TrigFields() {
    for (auto& [n, g] : generators) ca_clear(&g, ctx);
  }
  TrigFields(const TrigFields&) = delete;
  TrigFields& operator=(const TrigFields&) = delete;

  const ca_struct* generator(long n) {
    auto it = generators.find(n);
    if (it != generators.end()) return &it->second;
    ca_struct& g = generators[n];
    ca_init(&g, ctx);
    Qqbar c;
    qqbar_cos_pi(c.v, 1, static_cast<ulong>(n));
    ca_set_qqbar(&g, c.v, ctx);
    return &g;
  }
  // N when `field` is Q(cos(π/N)) of one of ours.
  long order(ca_field_srcptr field) const {
    for (const auto& [n, g] : generators)
      if (CA_FIELD(&g, ctx) == field) return n;
    return 0;
  }

  ca_ctx_struct* ctx;
  std::map<long, ca_struct> generators;  // map nodes do not move: the ca_structs stay put
};

namespace {
constexpr slong k_enclosure_bits = 128;
constexpr slong k_decision_bits = 4096;
// How far Ziv's strategy may raise the precision for a transcendental function of an exact
// argument (enough for sin(10^10000)).
constexpr slong k_max_ziv_bits = 1 << 18;

ca_ctx_struct* ctx_of(const Number& x) { return Inspector::ctx(x); }

double ball_to_double(const arb_t x) { return arf_get_d(arb_midref(x), ARF_RND_NEAR); }

constexpr long k_max_trig_field_degree = 96;

// The degree of the field Q(cos(π/N)): φ(2N)/2, and 1 for N ≤ 2 (cos π = −1, cos(π/2) = 0).
long trig_degree(long n) { return n <= 2 ? 1 : static_cast<long>(n_euler_phi(static_cast<ulong>(2 * n)) / 2); }

// ---- the budget ----

// The degree a generator adds to a field: an algebraic number's own degree, 1 for π (it adds no
// algebraic degree, and polynomials in π stay small), 2 for a square root; any other function is
// past every budget.
double ext_degree(ca_ext_srcptr e) {
  if (CA_EXT_IS_QQBAR(e)) return static_cast<double>(qqbar_degree(CA_EXT_QQBAR(e)));
  if (CA_EXT_HEAD(e) == CA_Pi) return 1.0;
  if (CA_EXT_HEAD(e) == CA_Sqrt) return 2.0;
  return std::numeric_limits<double>::infinity();
}

// The product of the generators' degrees of the field both values would share: an upper bound
// of the degree of the field an operation on them works in.
double union_degree(const ca_struct* a, const ca_struct* b) {
  ca_field_srcptr fa = CA_FIELD(a, nullptr);
  ca_field_srcptr fb = CA_FIELD(b, nullptr);
  double d = 1.0;
  for (slong i = 0; i < CA_FIELD_LENGTH(fa); ++i) d *= ext_degree(CA_FIELD_EXT_ELEM(fa, i));
  if (fb == fa) return d;
  for (slong j = 0; j < CA_FIELD_LENGTH(fb); ++j) {
    ca_ext_srcptr e = CA_FIELD_EXT_ELEM(fb, j);
    bool shared = false;
    for (slong i = 0; i < CA_FIELD_LENGTH(fa) && !shared; ++i) shared = CA_FIELD_EXT_ELEM(fa, i) == e;
    if (!shared) d *= ext_degree(e);
  }
  return d;
}


bool within_budget(const Context& ctx, double degree) {
  return ctx.limits.strict || degree <= static_cast<double>(ctx.limits.max_degree);
}

// cos(kπ/N) = T_k(cos(π/N)), by the Chebyshev ladder: from (T_m, T_{m+1}) to (T_{2m}, T_{2m+1})
// or (T_{2m+1}, T_{2m+2}) with T_{2m} = 2T_m² − 1 and T_{2m+1} = 2T_m T_{m+1} − T_1.
void chebyshev(ca_t out, ulong k, const ca_struct* y, ca_ctx_struct* ctx) {
  if (k == 0) {
    ca_one(out, ctx);
    return;
  }
  ca_t a, b, t;
  ca_init(a, ctx);
  ca_init(b, ctx);
  ca_init(t, ctx);
  ca_one(a, ctx);
  ca_set(b, y, ctx);
  for (int bit = FLINT_BIT_COUNT(k) - 1; bit >= 0; --bit) {
    ca_mul(t, a, b, ctx);  // T_{2m+1} = 2 T_m T_{m+1} − y
    ca_mul_si(t, t, 2, ctx);
    ca_sub(t, t, y, ctx);
    if ((k >> bit) & 1UL) {
      ca_sqr(b, b, ctx);  // T_{2m+2} = 2 T_{m+1}² − 1
      ca_mul_si(b, b, 2, ctx);
      ca_sub_si(b, b, 1, ctx);
      ca_swap(a, t, ctx);
    } else {
      ca_sqr(a, a, ctx);  // T_{2m} = 2 T_m² − 1
      ca_mul_si(a, a, 2, ctx);
      ca_sub_si(a, a, 1, ctx);
      ca_swap(b, t, ctx);
    }
  }
  ca_swap(out, a, ctx);
  ca_clear(a, ctx);
  ca_clear(b, ctx);
  ca_clear(t, ctx);
}

// x, an element of Q(cos(π/N)), rewritten in Q(cos(π/L)) for a multiple L of N: its polynomial
// in the field's generator g evaluated by Horner's rule at g written in Q(cos(π/L)). The
// generator is cos(π/N) itself, or √D for the quadratic fields (N = 4, 6) that Calcium writes
// over √D: there cos(π/N) = a + b√D, so √D = (cos(π/N) − a)/b, and cos(π/N) = T_{L/N}(cos(π/L)).
void embed_trig(ca_t out, const ca_struct* x, long n, long l, Context& c) {
  ca_ctx_struct* ctx = raw(c);
  const nf_struct* nf = CA_FIELD_NF(CA_FIELD(x, ctx));
  slong degree = fmpq_poly_degree(nf->pol);
  ca_t y, acc, coeff;
  ca_init(y, ctx);
  ca_init(acc, ctx);
  ca_init(coeff, ctx);
  chebyshev(y, static_cast<ulong>(l / n), c.trig_fields().generator(l), ctx);
  Fmpq q, a, b;
  if (degree == 2) {
    const ca_struct* cn = c.trig_fields().generator(n);
    nf_elem_get_coeff_fmpq(a.v, CA_NF_ELEM(cn), 0, nf);
    nf_elem_get_coeff_fmpq(b.v, CA_NF_ELEM(cn), 1, nf);
    ca_set_fmpq(coeff, a.v, ctx);
    ca_sub(y, y, coeff, ctx);
    ca_set_fmpq(coeff, b.v, ctx);
    ca_div(y, y, coeff, ctx);
  }
  for (slong i = degree - 1; i >= 0; --i) {
    nf_elem_get_coeff_fmpq(q.v, CA_NF_ELEM(x), i, nf);
    ca_mul(acc, acc, y, ctx);
    ca_set_fmpq(coeff, q.v, ctx);
    ca_add(acc, acc, coeff, ctx);
  }
  ca_swap(out, acc, ctx);
  ca_clear(y, ctx);
  ca_clear(acc, ctx);
  ca_clear(coeff, ctx);
}

}  // namespace

double field_degree(const ca_struct* a) { return union_degree(a, a); }

long trig_order(const Number& x) {
  if (!x.is_exact() || x.is_symbolic()) return 0;
  const ca_struct* v = Inspector::ca(x);
  ca_ctx_struct* ctx = ctx_of(x);
  if (!ca_is_nf_elem(v, ctx)) return 0;
  return x.context().trig_fields().order(CA_FIELD(v, ctx));
}

void trig_value(ca_t out, Context& ctx, long k, long n) {
  long period = 2 * n;
  k %= period;
  if (k < 0) k += period;
  chebyshev(out, static_cast<ulong>(k), ctx.trig_fields().generator(n), raw(ctx));
}

void to_ball(arb_t out, const Number& x, slong bits) {
  if (x.is_symbolic()) needs_numbers(x);
  if (!x.is_exact()) {
    arb_set(out, Inspector::ball(x));
    return;
  }
  const ca_struct* v = Inspector::ca(x);
  ca_ctx_struct* ctx = ctx_of(x);
  if (ca_is_qq_elem(v, ctx)) {
    arb_set_fmpq(out, CA_FMPQ(v), bits);
    return;
  }
  Acb z;
  ca_get_acb_accurate_parts(z.v, v, bits, ctx);
  arb_set(out, acb_realref(z.v));
}

bool as_pi_multiple(const Number& x, Fmpq& r) {
  ca_ctx_struct* ctx = ctx_of(x);
  if (ca_is_qq_elem(Inspector::ca(x), ctx)) {
    if (!fmpq_is_zero(CA_FMPQ(Inspector::ca(x)))) return false;
    fmpq_zero(r.v);
    return true;
  }
  ca_t pi, q;
  ca_init(pi, ctx);
  ca_init(q, ctx);
  ca_pi(pi, ctx);
  ca_div(q, Inspector::ca(x), pi, ctx);
  bool ok = ca_is_qq_elem(q, ctx) && ca_get_fmpq(r.v, q, ctx);
  ca_clear(pi, ctx);
  ca_clear(q, ctx);
  return ok;
}

namespace {

// p and q of r = p/q, p reduced modulo 2q (sin and cos have period 2π), when q fits in a long.
bool small_fraction(const Fmpq& r, slong& p, long& q) {
  if (fmpz_bits(fmpq_denref(r.v)) > 40) return false;
  Fmpz period, rest;
  fmpz_mul_ui(period.v, fmpq_denref(r.v), 2);
  fmpz_fdiv_r(rest.v, fmpq_numref(r.v), period.v);
  p = fmpz_get_si(rest.v);
  q = fmpz_get_si(fmpq_denref(r.v));
  return true;
}

Number from_qqbar(Context& ctx, const qqbar_t v) {
  Number out = Inspector::blank(ctx);
  ca_set_qqbar(Inspector::ca(out), v, raw(ctx));
  return out;
}

Number pi_times(Context& ctx, slong p, ulong q) {
  Number out = Number::pi(ctx);
  ca_mul_si(Inspector::ca(out), Inspector::ca(out), p, raw(ctx));
  ca_div_ui(Inspector::ca(out), Inspector::ca(out), q, raw(ctx));
  return out;
}

// A ball that no longer allows the one rule for balls (:help exact): one around 0 wider than the
// digits a decimal shows (10^-digits; a ball that contains 0 counts as 0 only when it is
// narrower), or one away from 0 with no correct digit ([1, 3] prints as nothing true). Such a
// value is refused where it is made, before any decision or decimal is taken from it.
void check_digits(const Context& ctx, const arb_t v) {
  bool lost = arb_contains_zero(v) ? mag_cmp_2exp_si(arb_radref(v), -(ctx.precision() - Context::k_guard_bits)) > 0
                                   : arb_rel_accuracy_bits(v) < 4;
  if (!lost) return;
  char radius[32];
  std::snprintf(radius, sizeof radius, "%.1e", mag_get_d(arb_radref(v)));
  throw NumberError(std::string("the approximate result has lost its digits (it is known only to within ±") + radius +
                    "): precision ran out; give the input exactly or raise --digits");
}

Number ball_result(Context& ctx, const arb_t v) {
  if (!arb_is_finite(v)) throw NumberError("the result is not a finite number");
  check_digits(ctx, v);
  Number out = Inspector::blank_ball(ctx);
  arb_set(Inspector::ball(out), v);
  return out;
}

}  // namespace

// ---- Context ----

Context::Context() {
  auto* ctx = new ca_ctx_struct;
  ca_ctx_init(ctx);
  // Bound the work of a single operation: Calcium gives up (answers "unknown") past these rather
  // than running away, and we then decide numerically or report an error.
  ca_ctx_set_option(ctx, CA_OPT_PREC_LIMIT, 4096);
  ca_ctx_set_option(ctx, CA_OPT_QQBAR_DEG_LIMIT, 120);
  ctx_ = ctx;
  trig_ = new TrigFields(ctx);
  symbols_ = new Symbols;
  // Q(√2) = Q(cos(π/4)) and Q(√3) = Q(cos(π/6)), however a value got there (√2 from normalising
  // an axis, say), mix with the other fields of trigonometry by rewriting rather than by search.
  trig_->generator(4);
  trig_->generator(6);
  set_digits(15);
}

Context::~Context() {
  auto* ctx = static_cast<ca_ctx_struct*>(ctx_);
  delete symbols_;  // its polynomials hold Numbers of this context
  delete trig_;
  ca_ctx_clear(ctx);
  delete ctx;
}

void Context::set_digits(int digits) {
  precision_ = static_cast<long>(std::ceil(digits * 3.321928094887362)) + k_guard_bits;
}

// ---- lifetime ----

void Number::init_exact(Context& ctx) {
  ctx_ = &ctx;
  kind_ = Kind::exact;
  ca_init(static_cast<ca_struct*>(ca()), raw(ctx));
}

void Number::init_ball(Context& ctx) {
  ctx_ = &ctx;
  kind_ = Kind::approximate;
  arb_init(Inspector::ball(*this));
}

void Number::release() {
  if (ctx_ != nullptr) {
    if (kind_ == Kind::exact)
      ca_clear(static_cast<ca_struct*>(ca()), raw(*ctx_));
    else if (kind_ == Kind::symbolic)
      SymbolicAccess::release(*this);
    else
      arb_clear(Inspector::ball(*this));
  }
  ctx_ = nullptr;
}

Number::Number(long value) : ctx_(nullptr), kind_(Kind::free) {
  std::memcpy(storage_, &value, sizeof value);
}

long Number::free_value() const {
  long v;
  std::memcpy(&v, storage_, sizeof v);
  return v;
}

bool Number::adopt_context(const Number& rhs, Number& holder, const Number*& operand) {
  operand = &rhs;
  if (kind_ != Kind::free && rhs.kind_ != Kind::free) return true;
  if (kind_ == Kind::free && rhs.kind_ == Kind::free) return false;
  if (kind_ == Kind::free) {
    *this = integer(rhs.context(), free_value());
  } else {
    holder = integer(context(), rhs.free_value());
    operand = &holder;
  }
  return true;
}

namespace {

// Two free integers: their sum, difference or product while it fits, else a logic error (no
// context to hold more).
long free_arithmetic(long a, long b, char op) {
  long r = 0;
  bool overflow = op == '+' ? __builtin_add_overflow(a, b, &r)
                  : op == '-' ? __builtin_sub_overflow(a, b, &r)
                              : __builtin_mul_overflow(a, b, &r);
  if (overflow) throw std::logic_error("arithmetic of two context-free numbers past a long");
  return r;
}

}  // namespace

Number::Number(const Number& other) : ctx_(nullptr), kind_(other.kind_) {
  if (other.kind_ == Kind::free) std::memcpy(storage_, other.storage_, sizeof storage_);
  if (other.ctx_ == nullptr) return;
  if (other.kind_ == Kind::symbolic) {
    ctx_ = other.ctx_;
    std::memcpy(storage_, other.storage_, sizeof storage_);
    SymbolicAccess::retain(*this);
  } else if (other.kind_ == Kind::exact) {
    init_exact(*other.ctx_);
    ca_set(static_cast<ca_struct*>(ca()), Inspector::ca(other), raw(*ctx_));
  } else {
    init_ball(*other.ctx_);
    arb_set(Inspector::ball(*this), Inspector::ball(other));
  }
}

Number::Number(Number&& other) noexcept : ctx_(other.ctx_), kind_(other.kind_) {
  // Neither a ca_struct nor an arb_struct holds a pointer to itself, so their bytes can move.
  std::memcpy(storage_, other.storage_, sizeof storage_);
  other.ctx_ = nullptr;
}

Number& Number::operator=(const Number& other) {
  if (this == &other) return *this;
  if (ctx_ != nullptr && other.ctx_ == ctx_ && other.kind_ == kind_ && kind_ != Kind::symbolic) {
    if (kind_ == Kind::exact)
      ca_set(static_cast<ca_struct*>(ca()), Inspector::ca(other), raw(*ctx_));
    else
      arb_set(Inspector::ball(*this), Inspector::ball(other));
    return *this;
  }
  Number copy(other);
  return *this = std::move(copy);
}

Number& Number::operator=(Number&& other) noexcept {
  if (this == &other) return *this;
  release();
  ctx_ = other.ctx_;
  kind_ = other.kind_;
  std::memcpy(storage_, other.storage_, sizeof storage_);
  other.ctx_ = nullptr;
  return *this;
}

Number::~Number() { release(); }

Context& Number::context() const {
  if (kind_ == Kind::free) throw std::logic_error("a context-free number used where a context is needed");
  if (ctx_ == nullptr) throw std::logic_error("use of an empty Number");
  return *ctx_;
}

// ---- construction ----

Number Number::integer(Context& ctx, long value) {
  Number out = Inspector::blank(ctx);
  ca_set_si(Inspector::ca(out), value, raw(ctx));
  return out;
}

Number Number::rational(Context& ctx, long num, long den) {
  if (den == 0) throw NumberError("division by zero");
  Number out = integer(ctx, num);
  ca_div_si(Inspector::ca(out), Inspector::ca(out), den, raw(ctx));
  return out;
}

Number Number::parse_decimal(Context& ctx, std::string_view text) {
  // mantissa digits (integer part and fraction), then an optional exponent
  Fmpz mantissa;
  long scale = 0;  // value = mantissa · 10^scale
  std::size_t i = 0;
  bool any_digit = false;
  std::string digits;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) digits += text[i], any_digit = true;
  if (i < text.size() && text[i] == '.') {
    ++i;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) digits += text[i], --scale, any_digit = true;
  }
  if (!any_digit) throw NumberError("malformed number '" + std::string(text) + "'");
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    long e = 0;
    bool any = false;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
      any = true;
      if (e < 1'000'000'000) e = e * 10 + (text[i] - '0');
    }
    if (!any) throw NumberError("malformed number '" + std::string(text) + "'");
    scale += negative ? -e : e;
  }
  if (i != text.size()) throw NumberError("malformed number '" + std::string(text) + "'");
  // ~3.33 bits a digit: refuse literals whose exact value would pass the size limit.
  long max_digits = ctx.limits.max_bits * 3 / 10;
  // significant digits: from the first nonzero one to the last, plus a positive exponent
  std::size_t first = digits.find_first_not_of('0');
  long significant = first == std::string::npos ? 0 : static_cast<long>(digits.size() - first);
  if (significant + std::max(scale, 0L) > max_digits || -scale > max_digits + significant) {
    // Zero is zero whatever its exponent.
    if (digits.find_first_not_of('0') != std::string::npos)
      throw NumberError("number '" + std::string(text) + "' is too large to hold exactly");
    return integer(ctx, 0);
  }
  fmpz_set_str(mantissa.v, digits.c_str(), 10);
  Fmpq value;
  Fmpz power;
  fmpz_set_ui(power.v, 10);
  fmpz_pow_ui(power.v, power.v, static_cast<ulong>(std::labs(scale)));
  if (scale >= 0) {
    fmpz_mul(fmpq_numref(value.v), mantissa.v, power.v);
    fmpz_one(fmpq_denref(value.v));
  } else {
    fmpz_set(fmpq_numref(value.v), mantissa.v);
    fmpz_set(fmpq_denref(value.v), power.v);
    fmpq_canonicalise(value.v);
  }
  Number out = Inspector::blank(ctx);
  ca_set_fmpq(Inspector::ca(out), value.v, raw(ctx));
  return out;
}

Number Number::parse_double(Context& ctx, std::string_view text) {
  // The literal's exact value rounded into a ball at the working precision: 0.1 is the ball
  // around 1/10, not the double nearest to it.
  Number exact = parse_decimal(ctx, text);
  return exact.to_approximate();
}

Number Number::pi(Context& ctx) {
  Number out = Inspector::blank(ctx);
  ca_pi(Inspector::ca(out), raw(ctx));
  return out;
}

Number Number::approximate(Context& ctx, double value) {
  if (!std::isfinite(value)) throw NumberError("the approximate result is not a finite number");
  Number out = Inspector::blank_ball(ctx);
  arb_set_d(Inspector::ball(out), value);
  return out;
}

// ---- size limits ----

void Number::check_size() const {
  if (kind_ != Kind::exact) return;
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(*ctx_);
  if (CA_IS_SPECIAL(x)) {
    throw NumberError(CA_IS_UNKNOWN(x) ? "the exact result could not be computed within the limits"
                                       : "the result is undefined");
  }
  if (ca_is_qq_elem(x, ctx)) {
    long bits = std::max(fmpz_bits(CA_FMPQ_NUMREF(x)), fmpz_bits(CA_FMPQ_DENREF(x)));
    if (bits > ctx_->limits.max_bits)
      throw NumberError("exact result too large (about " + std::to_string(bits * 3 / 10) +
                        " digits; the limit is " + std::to_string(ctx_->limits.max_bits * 3 / 10) + ")");
  }
}

// ---- arithmetic ----

namespace {
// The terms of an exact value's numerator and denominator in a field of several generators (1 for
// a rational or a number-field element): what a product of two such values costs.
double generic_terms(const ca_struct* x, ca_ctx_struct* ctx) {
  if (!ca_is_generic_elem(x, ctx)) return 1.0;
  const fmpz_mpoly_ctx_struct* mctx = CA_FIELD_MCTX(CA_FIELD(x, ctx), ctx);
  const fmpz_mpoly_q_struct* f = CA_MPOLY_Q(x);
  return static_cast<double>(fmpz_mpoly_length(fmpz_mpoly_q_numref(f), mctx) +
                             fmpz_mpoly_length(fmpz_mpoly_q_denref(f), mctx));
}
}  // namespace

template <typename ExactOp, typename BallOp>
Number& Number::combine(const Number& rhs, ExactOp exact, BallOp ball) {
  if (ctx_ == nullptr || rhs.ctx_ == nullptr) throw std::logic_error("use of an empty Number");
  ca_ctx_struct* ctx = raw(*ctx_);
  if (kind_ == Kind::exact && rhs.kind_ == Kind::exact &&
      (ctx_->limits.strict ||
       generic_terms(static_cast<const ca_struct*>(ca()), ctx) * generic_terms(Inspector::ca(rhs), ctx) <=
           static_cast<double>(ctx_->limits.max_generic_terms))) {
    ca_struct* a = static_cast<ca_struct*>(ca());
    const ca_struct* b = Inspector::ca(rhs);
    if (ca_is_qq_elem(a, ctx) || ca_is_qq_elem(b, ctx) || CA_FIELD(a, ctx) == CA_FIELD(b, ctx)) {
      exact(a, b, ctx);
      check_size();
      return *this;
    }
    long na = trig_order(*this), nb = trig_order(rhs);
    // Two quadratic fields (√2 and √3) stay Calcium's field of both, which prints as √2 + √3.
    if (na != 0 && nb != 0 && std::max(trig_degree(na), trig_degree(nb)) > 2) {
      // Two fields of exact trigonometry: both in the field of lcm(N₁, N₂), if it is in budget.
      long l = std::lcm(na, nb);
      if (within_budget(*ctx_, static_cast<double>(trig_degree(l)))) {
        ca_t b2;
        ca_init(b2, ctx);
        embed_trig(b2, b, nb, l, *ctx_);
        if (na != l) embed_trig(a, a, na, l, *ctx_);
        exact(a, b2, ctx);
        ca_clear(b2, ctx);
        check_size();
        return *this;
      }
    } else if (within_budget(*ctx_, union_degree(a, b))) {
      exact(a, b, ctx);
      check_size();
      return *this;
    }
  }
  // In balls: an exact operand is evaluated to the working precision first.
  slong prec = ctx_->precision();
  Arb x, y, r;
  to_ball(x.v, *this, prec);
  to_ball(y.v, rhs, prec);
  ball(r.v, x.v, y.v, prec);
  *this = ball_result(*ctx_, r.v);
  return *this;
}

Number Number::operator-() const {
  if (kind_ == Kind::free) return Number(free_arithmetic(0, free_value(), '-'));
  if (kind_ == Kind::symbolic) return symbolic_neg(*this);
  Number out(*this);
  if (out.kind_ == Kind::exact)
    ca_neg(Inspector::ca(out), Inspector::ca(out), raw(context()));
  else
    arb_neg(Inspector::ball(out), Inspector::ball(out));
  return out;
}

Number& Number::operator+=(const Number& rhs) {
  Number holder;
  const Number* b = nullptr;
  if (!adopt_context(rhs, holder, b)) return *this = Number(free_arithmetic(free_value(), rhs.free_value(), '+'));
  const Number& rhs_ = *b;
  if (kind_ == Kind::symbolic || rhs_.kind_ == Kind::symbolic) return *this = symbolic_add(*this, rhs_, false);
  return combine(rhs_, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_add(a, a, b, c); },
                 [](arb_t r, const arb_t a, const arb_t b, slong p) { arb_add(r, a, b, p); });
}

Number& Number::operator-=(const Number& rhs) {
  Number holder;
  const Number* b = nullptr;
  if (!adopt_context(rhs, holder, b)) return *this = Number(free_arithmetic(free_value(), rhs.free_value(), '-'));
  const Number& rhs_ = *b;
  if (kind_ == Kind::symbolic || rhs_.kind_ == Kind::symbolic) return *this = symbolic_add(*this, rhs_, true);
  return combine(rhs_, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_sub(a, a, b, c); },
                 [](arb_t r, const arb_t a, const arb_t b, slong p) { arb_sub(r, a, b, p); });
}

Number& Number::operator*=(const Number& other) {
  Number holder;
  const Number* b = nullptr;
  if (!adopt_context(other, holder, b)) return *this = Number(free_arithmetic(free_value(), other.free_value(), '*'));
  const Number& rhs = *b;
  // 0·x = 0 exactly for every finite x, ball or not: a zero axis component of a rotation stays 0.
  if (is_exact() && is_zero()) return *this;
  if (rhs.is_exact() && rhs.is_zero()) return *this = rhs;
  if (kind_ == Kind::symbolic || rhs.kind_ == Kind::symbolic) return *this = symbolic_mul(*this, rhs);
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_mul(a, a, b, c); },
                 [](arb_t r, const arb_t a, const arb_t b, slong p) { arb_mul(r, a, b, p); });
}

Number& Number::operator/=(const Number& other) {
  Number holder;
  const Number* b = nullptr;
  if (!adopt_context(other, holder, b)) {
    if (other.free_value() == 0) throw NumberError("division by zero");
    if (free_value() % other.free_value() != 0) throw std::logic_error("a fraction of two context-free numbers");
    return *this = Number(free_value() / other.free_value());
  }
  const Number& rhs = *b;
  if (rhs.is_zero()) {
    throw NumberError(rhs.is_exact() ? "division by zero"
                                     : "division by zero (the divisor is 0 to within the working precision)");
  }
  if (is_exact() && is_zero()) return *this;
  if (kind_ == Kind::symbolic || rhs.kind_ == Kind::symbolic) return *this = symbolic_div(*this, rhs);
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_div(a, a, b, c); },
                 [](arb_t r, const arb_t a, const arb_t b, slong p) { arb_div(r, a, b, p); });
}

// ---- comparison ----

int Number::sign() const {
  if (kind_ == Kind::free) return free_value() > 0 ? 1 : free_value() < 0 ? -1 : 0;
  if (kind_ == Kind::symbolic) needs_numbers(*this);
  if (kind_ == Kind::approximate) {
    const arb_struct* b = Inspector::ball(*this);
    return arb_is_positive(b) ? 1 : arb_is_negative(b) ? -1 : 0;
  }
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return fmpq_sgn(CA_FMPQ(x));
  truth_t zero = ca_check_is_zero(x, ctx);
  if (zero == T_TRUE) return 0;
  Arb ball;
  for (slong bits = k_enclosure_bits; bits <= k_decision_bits; bits *= 2) {
    to_ball(ball.v, *this, bits);
    if (arb_is_positive(ball.v)) return 1;
    if (arb_is_negative(ball.v)) return -1;
  }
  if (zero == T_FALSE) {
    // Known nonzero but tinier than 2^-4096: refine until the sign shows.
    for (slong bits = 2 * k_decision_bits; bits <= 8 * k_decision_bits; bits *= 2) {
      to_ball(ball.v, *this, bits);
      if (arb_is_positive(ball.v)) return 1;
      if (arb_is_negative(ball.v)) return -1;
    }
  }
  // Undecided, and 4096 bits show nothing but zero: taken as zero, and said.
  ctx_->events.warn("a value the exact arithmetic could not tell from 0 is within 2^-4096 of it and is taken as 0");
  return 0;
}

bool Number::is_zero() const {
  if (kind_ == Kind::free) return free_value() == 0;
  if (kind_ == Kind::symbolic) return false;  // a symbolic value that reduces to a constant is a number
  if (kind_ == Kind::approximate) return arb_contains_zero(Inspector::ball(*this));
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return fmpq_is_zero(CA_FMPQ(x));
  if (ca_is_nf_elem(x, ctx)) return false;  // a field element that is 0 is condensed to the rational 0
  truth_t zero = ca_check_is_zero(x, ctx);
  if (zero != T_UNKNOWN) return zero == T_TRUE;
  return sign() == 0;
}

bool Number::is_one() const {
  if (kind_ == Kind::free) return free_value() == 1;
  if (kind_ == Kind::symbolic) return false;
  if (kind_ == Kind::approximate) return arb_contains_si(Inspector::ball(*this), 1);
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return fmpq_is_one(CA_FMPQ(x));
  if (ca_is_nf_elem(x, ctx)) return false;
  return compare(*this, one()) == 0;
}

bool operator==(const Number& a, const Number& b) {
  if (a.is_symbolic() || b.is_symbolic()) return symbolic_equal(a, b);
  return compare(a, b) == 0;
}

int compare(const Number& a, const Number& b) {
  if (a.kind_ == Number::Kind::free && b.kind_ == Number::Kind::free)
    return a.free_value() < b.free_value() ? -1 : a.free_value() > b.free_value() ? 1 : 0;
  if (a.kind_ == Number::Kind::free) return -compare(b, a);
  if (b.kind_ == Number::Kind::free) return compare(a, Number::integer(a.context(), b.free_value()));
  if (a.is_symbolic() || b.is_symbolic()) {
    if (symbolic_equal(a, b)) return 0;
    needs_numbers(a.is_symbolic() ? a : b);
  }
  if (a.is_exact() && b.is_exact()) {
    ca_ctx_struct* ctx = ctx_of(a);
    const ca_struct* x = Inspector::ca(a);
    const ca_struct* y = Inspector::ca(b);
    if (ca_is_qq_elem(x, ctx) && ca_is_qq_elem(y, ctx)) return fmpq_cmp(CA_FMPQ(x), CA_FMPQ(y));
  }
  return (a - b).sign();
}

bool Number::is_rational() const {
  if (kind_ == Kind::free) return true;
  if (kind_ != Kind::exact) return false;
  if (kind_ != Kind::exact) return false;  // a ball, or symbolic
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return true;
  if (ca_is_nf_elem(x, ctx)) return false;
  return ca_check_is_rational(x, ctx) == T_TRUE;
}

bool Number::to_long(long& out) const {
  if (kind_ == Kind::free) {
    out = free_value();
    return true;
  }
  if (kind_ != Kind::exact) return false;
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_nf_elem(x, ctx)) return false;
  Fmpz z;
  if (!ca_get_fmpz(z.v, x, ctx)) return false;
  if (!fmpz_fits_si(z.v)) return false;
  out = fmpz_get_si(z.v);
  return true;
}

double Number::to_double() const {
  if (kind_ == Kind::free) return static_cast<double>(free_value());
  if (kind_ == Kind::symbolic) needs_numbers(*this);
  if (kind_ == Kind::approximate) return ball_to_double(Inspector::ball(*this));
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) {
    // Both parts exact in a double: one IEEE division rounds the quotient correctly.
    const fmpz* num = CA_FMPQ_NUMREF(x);
    const fmpz* den = CA_FMPQ_DENREF(x);
    if (fmpz_bits(num) <= 53 && fmpz_bits(den) <= 53)
      return static_cast<double>(fmpz_get_si(num)) / static_cast<double>(fmpz_get_si(den));
  }
  Arb ball;
  to_ball(ball.v, *this, k_enclosure_bits);
  return ball_to_double(ball.v);
}

Number Number::to_approximate() const {
  if (kind_ == Kind::symbolic) needs_numbers(*this);
  Context& ctx = context();
  if (kind_ == Kind::approximate) return *this;
  Arb ball;
  to_ball(ball.v, *this, ctx.precision());
  return ball_result(ctx, ball.v);
}


// ---- functions ----

namespace {

// f(x) as a ball. For an exact x the precision rises until the result has the working precision
// (Ziv's strategy), so that a large argument loses nothing; a ball argument goes through once,
// its radius carried into the result.
template <typename ArbFn>
Number ball_function(const Number& x, ArbFn fn) {
  Context& ctx = x.context();
  slong target = ctx.precision();
  Arb in, out;
  if (!x.is_exact()) {
    fn(out.v, Inspector::ball(x), target);
    return ball_result(ctx, out.v);
  }
  for (slong bits = target + 16;; bits *= 2) {
    to_ball(in.v, x, bits);
    fn(out.v, in.v, bits);
    if (arb_rel_accuracy_bits(out.v) >= target || (arb_is_exact(out.v) && arb_is_finite(out.v))) break;
    if (bits > k_max_ziv_bits) {
      if (arb_is_finite(out.v) && !arb_contains_zero(out.v)) break;
      throw NumberError("the result needs more than " + std::to_string(k_max_ziv_bits) +
                        " bits of precision (the argument is too large)");
    }
  }
  arb_set_round(out.v, out.v, target);
  return ball_result(ctx, out.v);
}

// x as a qqbar when x is exact and algebraic of degree at most `max_degree`.
bool get_algebraic(const Number& x, Qqbar& out, double max_degree) {
  if (!x.is_exact()) return false;
  ca_ctx_struct* ctx = ctx_of(x);
  if (field_degree(Inspector::ca(x)) > max_degree) return false;
  return ca_get_qqbar(out.v, Inspector::ca(x), ctx);
}

}  // namespace

Number sqrt(const Number& x) {
  if (x.is_symbolic()) return symbolic_sqrt(x);
  int s = x.sign();
  if (s < 0) throw NumberError("square root of a negative number");
  if (s == 0 && x.is_exact()) return x.zero();
  auto in_balls = [](arb_t r, const arb_t a, slong p) { arb_sqrtpos(r, a, p); };
  if (!x.is_exact()) return ball_function(x, in_balls);
  Context& ctx = x.context();
  const ca_struct* v = Inspector::ca(x);
  ca_ctx_struct* c = raw(ctx);
  if (ca_is_qq_elem(v, c)) {
    // A large radicand's square factors could take minutes to find: past the limit √x is exact
    // only when x is a square.
    long bits = std::max(fmpz_bits(CA_FMPQ_NUMREF(v)), fmpz_bits(CA_FMPQ_DENREF(v)));
    if (bits > ctx.limits.max_sqrt_bits && !ctx.limits.strict) {
      if (!fmpz_is_square(CA_FMPQ_NUMREF(v)) || !fmpz_is_square(CA_FMPQ_DENREF(v))) return ball_function(x, in_balls);
    }
  } else if (!within_budget(ctx, 2 * field_degree(v))) {
    return ball_function(x, in_balls);
  }
  Number out = Inspector::blank(ctx);
  ca_sqrt(Inspector::ca(out), v, c);
  Inspector::checked(out);
  return out;
}

Number abs(const Number& x) { return x.sign() < 0 ? -x : x; }

Number exp(const Number& x) {
  if (x.is_symbolic()) needs_numbers(x);
  if (x.is_exact() && x.is_zero()) return x.one();
  return ball_function(x, [](arb_t r, const arb_t a, slong p) { arb_exp(r, a, p); });
}

Number log(const Number& x) {
  if (x.is_symbolic()) needs_numbers(x);
  if (x.sign() <= 0) throw NumberError("log needs a positive argument");
  if (x.is_exact() && x.is_one()) return x.zero();
  return ball_function(x, [](arb_t r, const arb_t a, slong p) { arb_log(r, a, p); });
}

namespace {

enum class Trig { sin, cos, tan };

// sin, cos or tan of p·π/q exactly, in Q(cos(π/N)) or (degree 2 or less) the quadratic field
// qqbar gives; false when the field is past the budget.
bool exact_trig(Number& out, Context& ctx, Trig which, slong p, long q) {
  long n = q % 2 == 0 ? q : 2 * q;
  long degree = trig_degree(n);
  if (degree == 2) ctx.trig_fields().generator(n);  // Q(√2) or Q(√3): known as a field of trigonometry
  bool in_budget = degree <= ctx.limits.max_degree;
  // past the budget, :exact strict still computes it exactly (up to the denominator limit),
  // however long it takes
  if (!in_budget && !(ctx.limits.strict && q <= ctx.limits.max_trig_denominator)) return false;
  // Q(cos(π/N)) up to degree 96 (whole and half degrees) is fast to work in (bench_budget); past
  // it, under :exact strict, the value is a qqbar of its own, as qqbar_tan_pi gives it at once
  if (degree <= 2 || degree > k_max_trig_field_degree) {
    Qqbar v;
    switch (which) {
      case Trig::sin: qqbar_sin_pi(v.v, p, static_cast<ulong>(q)); break;
      case Trig::cos: qqbar_cos_pi(v.v, p, static_cast<ulong>(q)); break;
      case Trig::tan:
        if (!qqbar_tan_pi(v.v, p, static_cast<ulong>(q)))
          throw NumberError("tan is undefined where cos is 0 (an odd multiple of π/2)");
        break;
    }
    out = from_qqbar(ctx, v.v);
    return true;
  }
  // cos(pπ/q) = cos(kπ/N) with k = pN/q; sin(pπ/q) = cos(π/2 − pπ/q) = cos((N/2 − k)π/N)
  long k = p * (n / q);
  out = Inspector::blank(ctx);
  ca_ctx_struct* c = raw(ctx);
  if (which == Trig::cos) {
    trig_value(Inspector::ca(out), ctx, k, n);
  } else if (which == Trig::sin) {
    trig_value(Inspector::ca(out), ctx, n / 2 - k, n);
  } else {
    ca_t cosine;
    ca_init(cosine, c);
    trig_value(cosine, ctx, k, n);
    bool undefined = ca_check_is_zero(cosine, c) == T_TRUE;
    if (!undefined) {
      trig_value(Inspector::ca(out), ctx, n / 2 - k, n);
      ca_div(Inspector::ca(out), Inspector::ca(out), cosine, c);
    }
    ca_clear(cosine, c);
    if (undefined) throw NumberError("tan is undefined where cos is 0 (an odd multiple of π/2)");
  }
  return true;
}

Number trig(const Number& x, Trig which) {
  if (x.is_symbolic()) {
    if (which == Trig::tan) needs_numbers(x);
    return symbolic_trig(x, which == Trig::sin);
  }
  if (x.is_exact()) {
    Fmpq r;
    slong p;
    long q;
    Number out;
    if (as_pi_multiple(x, r) && small_fraction(r, p, q) && exact_trig(out, x.context(), which, p, q)) return out;
  }
  switch (which) {
    case Trig::sin: return ball_function(x, [](arb_t o, const arb_t a, slong pr) { arb_sin(o, a, pr); });
    case Trig::cos: return ball_function(x, [](arb_t o, const arb_t a, slong pr) { arb_cos(o, a, pr); });
    case Trig::tan: break;
  }
  Number c = trig(x, Trig::cos);
  if (c.is_zero()) throw NumberError("tan is undefined where cos is 0 (an odd multiple of π/2)");
  return ball_function(x, [](arb_t o, const arb_t a, slong pr) { arb_tan(o, a, pr); });
}

// In a field of exact trigonometry Q(cos(π/N)): the angle kπ/M (M = N or 2N) whose cos, sin or
// tan is x, for the k the ball proposes, checked exactly.
bool trig_field_inverse(const Number& x, Trig which, Fmpq& angle) {
  long n = trig_order(x);
  if (n == 0) return false;
  double d = x.to_double();
  double a = which == Trig::cos ? std::acos(std::clamp(d, -1.0, 1.0))
             : which == Trig::sin ? std::asin(std::clamp(d, -1.0, 1.0))
                                  : std::atan(d);
  Context& c = x.context();
  ca_ctx_struct* ctx = ctx_of(x);
  for (long m : {n, 2 * n}) {
    double t = a * static_cast<double>(m) / M_PI;
    long k = std::lround(t);
    if (std::fabs(t - static_cast<double>(k)) > 1e-6) continue;
    if (within_budget(c, static_cast<double>(trig_degree(m))) == false) continue;
    // cos(kπ/M) and sin(kπ/M) = cos((M/2 − k)π/M) in Q(cos(π/M)), with x rewritten there
    ca_t cosine, sine, y;
    ca_init(cosine, ctx);
    ca_init(sine, ctx);
    ca_init(y, ctx);
    trig_value(cosine, c, k, m);
    trig_value(sine, c, m / 2 - k, m);
    if (m == n)
      ca_set(y, Inspector::ca(x), ctx);
    else
      embed_trig(y, Inspector::ca(x), n, m, c);
    bool equal = false;
    switch (which) {
      case Trig::cos: equal = ca_check_equal(cosine, y, ctx) == T_TRUE; break;
      case Trig::sin: equal = ca_check_equal(sine, y, ctx) == T_TRUE; break;
      case Trig::tan:
        ca_mul(y, y, cosine, ctx);
        equal = ca_check_equal(sine, y, ctx) == T_TRUE;
        break;
    }
    ca_clear(cosine, ctx);
    ca_clear(sine, ctx);
    ca_clear(y, ctx);
    if (equal) {
      fmpq_set_si(angle.v, k, static_cast<ulong>(m));
      return true;
    }
  }
  return false;
}

}  // namespace

bool trig_field_acos(const Number& x, Fmpq& turns) { return trig_field_inverse(x, Trig::cos, turns); }

namespace {

// asin, acos or atan: exact when the result is p·π/q, recognised by qqbar for a value of small
// degree or in a field of exact trigonometry; otherwise a ball.
template <typename ArbFn>
Number inverse_trig(const Number& x, int (*pi_fraction)(slong*, ulong*, const qqbar_t), Trig which, ArbFn in_balls) {
  if (x.is_symbolic()) needs_numbers(x);
  if (x.is_exact()) {
    Context& ctx = x.context();
    Fmpq angle;
    if (trig_field_inverse(x, which, angle)) {
      Number out = Number::pi(ctx);
      Number r = Inspector::blank(ctx);
      ca_set_fmpq(Inspector::ca(r), angle.v, raw(ctx));
      return out * r;
    }
    Qqbar v;
    slong p;
    ulong q;
    if (trig_order(x) == 0 && get_algebraic(x, v, static_cast<double>(ctx.limits.max_degree)) &&
        pi_fraction(&p, &q, v.v))
      return pi_times(ctx, p, q);
  }
  return ball_function(x, in_balls);
}

}  // namespace

Number cos(const Number& x) { return trig(x, Trig::cos); }
Number sin(const Number& x) { return trig(x, Trig::sin); }
Number tan(const Number& x) { return trig(x, Trig::tan); }

Number asin(const Number& x) {
  if (compare(abs(x), x.one()) > 0) throw NumberError("asin needs an argument in [-1, 1]");
  return inverse_trig(x, qqbar_asin_pi, Trig::sin, [](arb_t r, const arb_t a, slong p) { arb_asin(r, a, p); });
}

Number acos(const Number& x) {
  if (compare(abs(x), x.one()) > 0) throw NumberError("acos needs an argument in [-1, 1]");
  return inverse_trig(x, qqbar_acos_pi, Trig::cos, [](arb_t r, const arb_t a, slong p) { arb_acos(r, a, p); });
}

Number atan(const Number& x) {
  return inverse_trig(x, qqbar_atan_pi, Trig::tan, [](arb_t r, const arb_t a, slong p) { arb_atan(r, a, p); });
}

Number atan2(const Number& y, const Number& x) {
  Context& ctx = x.context();
  int sx = x.sign(), sy = y.sign();
  if (!x.is_exact() || !y.is_exact()) {
    Arb bx, by, out;
    slong prec = ctx.precision();
    to_ball(bx.v, x, prec);
    to_ball(by.v, y, prec);
    // The one rule for balls: one that contains 0 counts as 0, so atan2(0, x < 0) is π, the end
    // of the range (−π, π] that it includes, and not the ball across the branch cut at ±π.
    if (sy == 0) {
      if (sx >= 0) return Number::approximate(ctx, 0.0);
      return Number::pi(ctx).to_approximate();
    }
    arb_atan2(out.v, by.v, bx.v, prec);
    if (!arb_is_finite(out.v)) {
      // x's ball contains 0 and y's sign is known: the angle is ±π/2 to within the precision
      arb_const_pi(out.v, prec);
      arb_mul_2exp_si(out.v, out.v, -1);
      if (sy < 0) arb_neg(out.v, out.v);
    }
    return ball_result(ctx, out.v);
  }
  if (sx == 0) {
    if (sy == 0) return Number::integer(ctx, 0);
    return pi_times(ctx, sy, 2);
  }
  Number t = atan(y / x);
  if (sx > 0) return t;
  return sy >= 0 ? t + Number::pi(ctx) : t - Number::pi(ctx);
}

namespace {
// |n| as an unsigned long, defined for LONG_MIN too (−LONG_MIN is not a long).
ulong magnitude_of(long n) { return n < 0 ? 0UL - static_cast<ulong>(n) : static_cast<ulong>(n); }
}  // namespace

Number pow(const Number& x, long n) {
  if (x.is_symbolic()) return symbolic_pow(x, n);
  Context& ctx = x.context();
  if (n < 0 && x.is_zero()) throw NumberError("division by zero (0 to a negative power)");
  auto in_balls = [n](arb_t out, const arb_t a, slong prec) {
    arb_pow_ui(out, a, magnitude_of(n), prec);
    if (n < 0) arb_inv(out, out, prec);
  };
  if (!x.is_exact()) return ball_function(x, in_balls);
  if (n > ctx.limits.max_exponent || n < -ctx.limits.max_exponent)
    throw NumberError("exponent " + std::to_string(n) + " is past the limit of " +
                      std::to_string(ctx.limits.max_exponent) + " for an exact power");
  const ca_struct* base = Inspector::ca(x);
  if (ca_is_qq_elem(base, raw(ctx))) {
    // |n|·log2 of the larger part is the result's size in bits: refuse before computing. Powers
    // of rationals are computed here, so that Calcium never keeps a large one as a symbolic power.
    Fmpz magnitude;
    fmpz_abs(magnitude.v, CA_FMPQ_NUMREF(base));
    double ln_num = fmpz_is_zero(magnitude.v) ? 0.0 : fmpz_dlog(magnitude.v);
    double log2_part = std::max(ln_num, fmpz_dlog(CA_FMPQ_DENREF(base))) / std::log(2.0);
    double bits = log2_part * static_cast<double>(magnitude_of(n));
    if (bits > static_cast<double>(ctx.limits.max_bits))
      throw NumberError("exact result too large (about " + std::to_string(static_cast<long>(bits * 0.30103)) +
                        " digits; the limit is " + std::to_string(ctx.limits.max_bits * 3 / 10) + ")");
    Fmpq r;
    fmpq_pow_si(r.v, CA_FMPQ(base), n);
    Number out = Inspector::blank(ctx);
    ca_set_fmpq(Inspector::ca(out), r.v, raw(ctx));
    Inspector::checked(out);
    return out;
  }
  // An irrational base: in its own field, and in balls past max_irrational_exponent, where the
  // exact form would be enormous.
  if (magnitude_of(n) > static_cast<ulong>(ctx.limits.max_irrational_exponent) && !ctx.limits.strict)
    return ball_function(x, in_balls);
  Number out = Inspector::blank(ctx);
  ca_pow_si(Inspector::ca(out), base, n, raw(ctx));
  Inspector::checked(out);
  return out;
}

Number pow(const Number& x, const Number& y) {
  if (y.is_symbolic()) needs_numbers(y);
  Context& ctx = x.context();
  long n;
  if (y.to_long(n)) return pow(x, n);
  int sx = x.sign();
  if (sx == 0) {
    if (y.sign() > 0) return x.is_exact() && y.is_exact() ? x.zero() : x.zero().to_approximate();
    throw NumberError("0 to a power that is not positive");
  }
  if (!x.is_exact() && y.is_exact() && y.is_rational()) {
    // a ball to an exact rational power p/q: real for a negative base when q is odd (∛(−8) = −2)
    Fmpq r;
    ca_get_fmpq(r.v, Inspector::ca(y), raw(ctx));
    if (sx < 0 && fmpz_is_even(fmpq_denref(r.v)))
      throw NumberError("a negative number to a power with an even root has no real value");
    Number out = ball_function(abs(x), [&r](arb_t o, const arb_t a, slong p) {
      Arb e;
      arb_set_fmpq(e.v, r.v, p);
      arb_pow(o, a, e.v, p);
    });
    return sx < 0 && fmpz_is_odd(fmpq_numref(r.v)) ? -out : out;
  }
  if (x.is_exact() && y.is_exact() && y.is_rational()) {
    Fmpq r;
    ca_get_fmpq(r.v, Inspector::ca(y), raw(ctx));
    if (fmpz_cmp_ui(fmpq_denref(r.v), 1000) > 0 || fmpz_bits(fmpq_numref(r.v)) > 17)
      throw NumberError("the exponent's numerator or denominator is past the limit for an exact power");
    bool odd_den = fmpz_is_odd(fmpq_denref(r.v));
    if (sx < 0 && !odd_den) throw NumberError("a negative number to a power with an even root has no real value");
    Number base = abs(x);
    double degree = field_degree(Inspector::ca(base)) * fmpz_get_d(fmpq_denref(r.v));
    if (within_budget(ctx, degree) && ca_is_qq_elem(Inspector::ca(base), raw(ctx))) {
      // a root of a rational as an algebraic number of its own degree, so that the budget can
      // weigh it (Calcium's own power would be a generator of unknown degree): ∜9 is √3
      Qqbar v;
      qqbar_set_fmpq(v.v, CA_FMPQ(Inspector::ca(base)));
      qqbar_root_ui(v.v, v.v, fmpz_get_ui(fmpq_denref(r.v)));
      Fmpz e;
      fmpz_abs(e.v, fmpq_numref(r.v));
      qqbar_pow_ui(v.v, v.v, fmpz_get_ui(e.v));
      if (fmpz_sgn(fmpq_numref(r.v)) < 0) qqbar_inv(v.v, v.v);
      Number out = from_qqbar(ctx, v.v);
      if (sx < 0 && fmpz_is_odd(fmpq_numref(r.v))) out = -out;
      return out;
    }
    if (within_budget(ctx, degree)) {
      Number out = Inspector::blank(ctx);
      ca_pow_fmpq(Inspector::ca(out), Inspector::ca(base), r.v, raw(ctx));
      Inspector::checked(out);
      if (sx < 0 && fmpz_is_odd(fmpq_numref(r.v))) out = -out;
      return out;
    }
    Number out = ball_function(base, [&r](arb_t o, const arb_t a, slong p) {
      Arb e;
      arb_set_fmpq(e.v, r.v, p);
      arb_pow(o, a, e.v, p);
    });
    if (sx < 0 && fmpz_is_odd(fmpq_numref(r.v))) out = -out;
    return out;
  }
  if (sx < 0) {
    // a negative base needs an integer exponent: a ball exponent that holds one integer only
    Arb e;
    to_ball(e.v, y, ctx.precision());
    Fmpz k;
    if (!y.is_exact() && arb_get_unique_fmpz(k.v, e.v) && fmpz_fits_si(k.v))
      return pow(x, fmpz_get_si(k.v)).to_approximate();
    throw NumberError("a negative number to an irrational power has no real value");
  }
  // x > 0: x^y = exp(y log x) in balls
  Arb bx, by, out;
  slong prec = ctx.precision();
  if (x.is_exact() && y.is_exact()) {
    Number lx = log(x);
    return exp(lx * y);
  }
  to_ball(bx.v, x, prec);
  to_ball(by.v, y, prec);
  arb_pow(out.v, bx.v, by.v, prec);
  return ball_result(ctx, out.v);
}

}  // namespace qc::number

namespace qc::number {
std::string engine_version() { return std::string("Calcium ") + calcium_version() + ", FLINT " + flint_version; }
}  // namespace qc::number
