// Number: construction, arithmetic, comparison and the elementary functions over Calcium.
//
// Exact trigonometry goes through qqbar (sin, cos of p·π/q are real algebraic numbers; Calcium's
// own ca_cos would leave them in a complex cyclotomic field that mixes badly with √n), and the
// inverse functions through qqbar_asin_pi and friends, which recognise rational multiples of π.
// Anything with no closed form is computed from a 128-bit enclosure and kept as an approximate
// double, so every approximate value is correctly rounded, and never passed off as exact.
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "number/calcium_access.hpp"

static_assert(sizeof(ca_struct) == 40, "Number's opaque storage must hold a ca_struct");

namespace qc::number {

namespace {
constexpr slong k_enclosure_bits = 128;
constexpr slong k_decision_bits = 512;

ca_ctx_struct* ctx_of(const Number& x) { return Inspector::ctx(x); }

// Evaluates an exact number to a 128-bit real ball.
void enclose(arb_t out, const Number& x, slong bits = k_enclosure_bits) {
  Acb z;
  ca_get_acb_accurate_parts(z.v, Inspector::ca(x), bits, ctx_of(x));
  arb_set(out, acb_realref(z.v));
}

double ball_to_double(const arb_t x) { return arf_get_d(arb_midref(x), ARF_RND_NEAR); }

// The rational r with x = r·π, if there is one (x exact).
bool as_pi_multiple(const Number& x, Fmpq& r) {
  ca_ctx_struct* ctx = ctx_of(x);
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

// p and q of r = p/q (p reduced modulo 2q, since sin and cos have period 2π) when q is within
// the trig limit.
bool small_fraction(const Fmpq& r, long max_den, slong& p, ulong& q) {
  if (fmpz_cmp_si(fmpq_denref(r.v), max_den) > 0) return false;
  Fmpz period, rest;
  fmpz_mul_ui(period.v, fmpq_denref(r.v), 2);
  fmpz_fdiv_r(rest.v, fmpq_numref(r.v), period.v);
  p = fmpz_get_si(rest.v);
  q = fmpz_get_ui(fmpq_denref(r.v));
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
}

Context::~Context() {
  auto* ctx = static_cast<ca_ctx_struct*>(ctx_);
  ca_ctx_clear(ctx);
  delete ctx;
}

// ---- lifetime ----

void Number::init_exact(Context& ctx) {
  ctx_ = &ctx;
  kind_ = Kind::exact;
  ca_init(static_cast<ca_struct*>(ca()), raw(ctx));
}

void Number::release() {
  if (ctx_ != nullptr && kind_ == Kind::exact) ca_clear(static_cast<ca_struct*>(ca()), raw(*ctx_));
  ctx_ = nullptr;
}

Number::Number(const Number& other) : ctx_(nullptr), kind_(other.kind_), approx_(other.approx_) {
  if (other.ctx_ == nullptr) return;
  if (other.kind_ == Kind::exact) {
    init_exact(*other.ctx_);
    ca_set(static_cast<ca_struct*>(ca()), Inspector::ca(other), raw(*ctx_));
  } else {
    ctx_ = other.ctx_;
  }
}

Number::Number(Number&& other) noexcept : ctx_(other.ctx_), kind_(other.kind_), approx_(other.approx_) {
  // A ca_struct holds no pointer to itself, so its bytes can move.
  std::memcpy(storage_, other.storage_, sizeof storage_);
  other.ctx_ = nullptr;
}

Number& Number::operator=(const Number& other) {
  if (this == &other) return *this;
  if (ctx_ != nullptr && kind_ == Kind::exact && other.ctx_ == ctx_ && other.kind_ == Kind::exact) {
    ca_set(static_cast<ca_struct*>(ca()), Inspector::ca(other), raw(*ctx_));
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
  approx_ = other.approx_;
  std::memcpy(storage_, other.storage_, sizeof storage_);
  other.ctx_ = nullptr;
  return *this;
}

Number::~Number() { release(); }

Context& Number::context() const {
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
  std::string s(text);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);  // glibc rounds decimal input correctly
  if (end != s.c_str() + s.size()) throw NumberError("malformed number '" + s + "'");
  if (!std::isfinite(v)) throw NumberError("number '" + s + "' is too large for a double");
  return approximate(ctx, v);
}

Number Number::pi(Context& ctx) {
  Number out = Inspector::blank(ctx);
  ca_pi(Inspector::ca(out), raw(ctx));
  return out;
}

Number Number::approximate(Context& ctx, double value) { return from_double(ctx, value); }

Number Number::from_double(Context& ctx, double value) {
  if (!std::isfinite(value)) throw NumberError("the approximate result is not a finite number");
  Number out;
  out.ctx_ = &ctx;
  out.kind_ = Kind::approximate;
  out.approx_ = value == 0.0 ? 0.0 : value;  // no negative zero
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

template <typename ExactOp, typename ApproxOp>
Number& Number::combine(const Number& rhs, ExactOp exact, ApproxOp approx) {
  if (ctx_ == nullptr || rhs.ctx_ == nullptr) throw std::logic_error("use of an empty Number");
  if (kind_ == Kind::exact && rhs.kind_ == Kind::exact) {
    exact(static_cast<ca_struct*>(ca()), Inspector::ca(rhs), raw(*ctx_));
    check_size();
  } else {
    *this = from_double(*ctx_, approx(to_double(), rhs.to_double()));
  }
  return *this;
}

Number Number::operator-() const {
  Number out(*this);
  if (out.kind_ == Kind::exact)
    ca_neg(Inspector::ca(out), Inspector::ca(out), raw(context()));
  else
    out.approx_ = out.approx_ == 0.0 ? 0.0 : -out.approx_;
  return out;
}

Number& Number::operator+=(const Number& rhs) {
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_add(a, a, b, c); },
                 [](double a, double b) { return a + b; });
}

Number& Number::operator-=(const Number& rhs) {
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_sub(a, a, b, c); },
                 [](double a, double b) { return a - b; });
}

Number& Number::operator*=(const Number& rhs) {
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_mul(a, a, b, c); },
                 [](double a, double b) { return a * b; });
}

Number& Number::operator/=(const Number& rhs) {
  if (rhs.is_zero()) throw NumberError("division by zero");
  return combine(rhs, [](ca_struct* a, const ca_struct* b, ca_ctx_struct* c) { ca_div(a, a, b, c); },
                 [](double a, double b) { return a / b; });
}

// ---- comparison ----

int Number::sign() const {
  if (kind_ == Kind::approximate) return (approx_ > 0) - (approx_ < 0);
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return fmpq_sgn(CA_FMPQ(x));
  truth_t zero = ca_check_is_zero(x, ctx);
  if (zero == T_TRUE) return 0;
  Arb ball;
  enclose(ball.v, *this, zero == T_FALSE ? k_enclosure_bits : k_decision_bits);
  if (arb_is_positive(ball.v)) return 1;
  if (arb_is_negative(ball.v)) return -1;
  if (zero == T_FALSE) {
    // Known nonzero but tiny: refine until the sign shows.
    for (slong bits = 2 * k_decision_bits; bits <= 16 * k_decision_bits; bits *= 2) {
      enclose(ball.v, *this, bits);
      if (arb_is_positive(ball.v)) return 1;
      if (arb_is_negative(ball.v)) return -1;
    }
  }
  // Calcium could not decide and 512 bits show nothing but zero: take it as zero, and say so.
  ++ctx_->numeric_decisions;
  return 0;
}

bool Number::is_zero() const {
  if (kind_ == Kind::approximate) return approx_ == 0.0;
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  if (ca_is_qq_elem(x, ctx)) return fmpq_is_zero(CA_FMPQ(x));
  truth_t zero = ca_check_is_zero(x, ctx);
  if (zero != T_UNKNOWN) return zero == T_TRUE;
  return sign() == 0;  // decided numerically, and counted, there
}

bool Number::is_one() const {
  if (kind_ == Kind::approximate) return approx_ == 1.0;
  return compare(*this, one()) == 0;
}

int compare(const Number& a, const Number& b) {
  if (!a.is_exact() || !b.is_exact()) {
    double x = a.to_double(), y = b.to_double();
    return (x > y) - (x < y);
  }
  ca_ctx_struct* ctx = ctx_of(a);
  const ca_struct* x = Inspector::ca(a);
  const ca_struct* y = Inspector::ca(b);
  if (ca_is_qq_elem(x, ctx) && ca_is_qq_elem(y, ctx)) return fmpq_cmp(CA_FMPQ(x), CA_FMPQ(y));
  return (a - b).sign();
}

bool Number::is_rational() const {
  if (kind_ != Kind::exact) return false;
  const ca_struct* x = static_cast<const ca_struct*>(ca());
  ca_ctx_struct* ctx = raw(context());
  return ca_is_qq_elem(x, ctx) || ca_check_is_rational(x, ctx) == T_TRUE;
}

bool Number::to_long(long& out) const {
  if (kind_ != Kind::exact) return false;
  Fmpz z;
  if (!ca_get_fmpz(z.v, static_cast<const ca_struct*>(ca()), raw(context()))) return false;
  if (!fmpz_fits_si(z.v)) return false;
  out = fmpz_get_si(z.v);
  return true;
}

double Number::to_double() const {
  if (kind_ == Kind::approximate) return approx_;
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
  if (ca_is_qq_elem(x, ctx))  // fmpq_get_d truncates; round to nearest from 128 bits instead
    arb_set_fmpq(ball.v, CA_FMPQ(x), k_enclosure_bits);
  else
    enclose(ball.v, *this);
  return ball_to_double(ball.v);
}

Number Number::to_approximate() const { return from_double(context(), to_double()); }

// ---- functions ----

namespace {

// f applied through a 128-bit ball: the approximate value of f(x) for exact x with no closed form.
template <typename ArbFn>
Number approx_via_ball(const Number& x, ArbFn fn) {
  Arb in, out;
  enclose(in.v, x);
  fn(out.v, in.v, k_enclosure_bits);
  if (!arb_is_finite(out.v)) throw NumberError("the result is not a finite number");
  return Number::approximate(x.context(), ball_to_double(out.v));
}

// x as a qqbar when x is exact and algebraic.
bool get_algebraic(const Number& x, Qqbar& out) {
  return x.is_exact() && ca_get_qqbar(out.v, Inspector::ca(x), ctx_of(x));
}

}  // namespace

Number sqrt(const Number& x) {
  int s = x.sign();
  if (s < 0) throw NumberError("square root of a negative number");
  if (!x.is_exact()) return Number::approximate(x.context(), std::sqrt(x.to_double()));
  Number out = Inspector::blank(x.context());
  ca_sqrt(Inspector::ca(out), Inspector::ca(x), ctx_of(x));
  Inspector::checked(out);
  return out;
}

Number abs(const Number& x) { return x.sign() < 0 ? -x : x; }

namespace {

// sin or cos: exact at p·π/q through qqbar, otherwise from a ball (or in doubles).
Number trig(const Number& x, double (*in_doubles)(double), void (*exact)(qqbar_t, slong, ulong),
            void (*in_balls)(arb_t, const arb_t, slong)) {
  if (!x.is_exact()) return Number::approximate(x.context(), in_doubles(x.to_double()));
  Fmpq r;
  slong p;
  ulong q;
  if (as_pi_multiple(x, r) && small_fraction(r, x.context().limits.max_trig_denominator, p, q)) {
    Qqbar v;
    exact(v.v, p, q);
    return from_qqbar(x.context(), v.v);
  }
  return approx_via_ball(x, in_balls);
}

// asin, acos or atan: exact when qqbar recognises the result as p·π/q.
Number inverse_trig(const Number& x, double (*in_doubles)(double), int (*pi_fraction)(slong*, ulong*, const qqbar_t),
                    void (*in_balls)(arb_t, const arb_t, slong)) {
  if (!x.is_exact()) return Number::approximate(x.context(), in_doubles(x.to_double()));
  Qqbar v;
  slong p;
  ulong q;
  if (get_algebraic(x, v) && pi_fraction(&p, &q, v.v)) return pi_times(x.context(), p, q);
  return approx_via_ball(x, in_balls);
}

}  // namespace

Number cos(const Number& x) {
  return trig(x, [](double d) { return std::cos(d); }, qqbar_cos_pi, arb_cos);
}

Number sin(const Number& x) {
  return trig(x, [](double d) { return std::sin(d); }, qqbar_sin_pi, arb_sin);
}

Number tan(const Number& x) {
  if (x.is_exact()) {
    // straight from qqbar: sin/cos would divide in a field of degree up to ~q/2, seconds for q ≈ 360
    Fmpq r;
    slong p;
    ulong q;
    if (as_pi_multiple(x, r) && small_fraction(r, x.context().limits.max_trig_denominator, p, q)) {
      Qqbar v;
      if (!qqbar_tan_pi(v.v, p, q)) throw NumberError("tan is undefined where cos is 0 (an odd multiple of π/2)");
      return from_qqbar(x.context(), v.v);
    }
  }
  Number c = cos(x);
  if (c.is_zero()) throw NumberError("tan is undefined where cos is 0 (an odd multiple of π/2)");
  return sin(x) / c;
}

Number asin(const Number& x) {
  if (compare(abs(x), x.one()) > 0) throw NumberError("asin needs an argument in [-1, 1]");
  return inverse_trig(x, [](double d) { return std::asin(d); }, qqbar_asin_pi, arb_asin);
}

Number acos(const Number& x) {
  if (compare(abs(x), x.one()) > 0) throw NumberError("acos needs an argument in [-1, 1]");
  return inverse_trig(x, [](double d) { return std::acos(d); }, qqbar_acos_pi, arb_acos);
}

Number atan(const Number& x) {
  return inverse_trig(x, [](double d) { return std::atan(d); }, qqbar_atan_pi, arb_atan);
}

Number atan2(const Number& y, const Number& x) {
  if (!x.is_exact() || !y.is_exact())
    return Number::approximate(x.context(), std::atan2(y.to_double(), x.to_double()));
  int sx = x.sign(), sy = y.sign();
  Context& ctx = x.context();
  if (sx == 0) {
    if (sy == 0) return Number::integer(ctx, 0);
    return pi_times(ctx, sy, 2);
  }
  Number t = atan(y / x);
  if (sx > 0) return t;
  return sy >= 0 ? t + Number::pi(ctx) : t - Number::pi(ctx);
}

Number pow(const Number& x, long n) {
  Context& ctx = x.context();
  if (n < 0 && x.is_zero()) throw NumberError("division by zero (0 to a negative power)");
  if (!x.is_exact()) return Number::approximate(ctx, std::pow(x.to_double(), static_cast<double>(n)));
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
    double bits = log2_part * static_cast<double>(std::labs(n));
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
  Number out = Inspector::blank(ctx);
  ca_pow_si(Inspector::ca(out), base, n, raw(ctx));
  Inspector::checked(out);
  return out;
}

Number pow(const Number& x, const Number& y) {
  Context& ctx = x.context();
  long n;
  if (y.to_long(n)) return pow(x, n);
  int sx = x.sign();
  if (sx == 0) {
    if (y.sign() > 0) return x.zero();
    throw NumberError("0 to a power that is not positive");
  }
  if (x.is_exact() && y.is_exact() && y.is_rational()) {
    Fmpq r;
    ca_get_fmpq(r.v, Inspector::ca(y), raw(ctx));
    if (fmpz_cmp_ui(fmpq_denref(r.v), 1000) > 0 || fmpz_bits(fmpq_numref(r.v)) > 17)
      throw NumberError("the exponent's numerator or denominator is past the limit for an exact power");
    bool odd_den = fmpz_is_odd(fmpq_denref(r.v));
    if (sx < 0 && !odd_den) throw NumberError("a negative number to a power with an even root has no real value");
    Number base = abs(x);
    Number out = Inspector::blank(ctx);
    ca_pow_fmpq(Inspector::ca(out), Inspector::ca(base), r.v, raw(ctx));
    Inspector::checked(out);
    if (sx < 0 && fmpz_is_odd(fmpq_numref(r.v))) out = -out;
    return out;
  }
  if (sx < 0 && !y.is_exact() && std::nearbyint(y.to_double()) == y.to_double())
    return Number::approximate(ctx, std::pow(x.to_double(), y.to_double()));  // an integer power
  if (sx < 0) throw NumberError("a negative number to an irrational power has no real value");
  if (x.is_exact() && !y.is_exact())
    return Number::approximate(ctx, std::pow(x.to_double(), y.to_double()));
  if (!x.is_exact()) return Number::approximate(ctx, std::pow(x.to_double(), y.to_double()));
  // exact x > 0, exact irrational y: x^y = exp(y log x) from balls
  Arb bx, by, out;
  enclose(bx.v, x);
  enclose(by.v, y);
  arb_pow(out.v, bx.v, by.v, k_enclosure_bits);
  if (!arb_is_finite(out.v)) throw NumberError("the result is not a finite number");
  return Number::approximate(ctx, ball_to_double(out.v));
}

}  // namespace qc::number

namespace qc::number {
std::string engine_version() { return std::string("Calcium ") + calcium_version() + ", FLINT " + flint_version; }
}  // namespace qc::number
