// The number type of quatcalc: a real number that is either exact (a Calcium ca_t: a rational, an
// algebraic number such as √2 or cos(π/8), or an expression in π) or approximate (an Arb ball: a
// midpoint and a radius that together are proven to contain the true value). Every operation says
// which it produced; an approximate operand makes the result approximate.
//
// Exact work is bounded by a budget decided before the work, from the operands alone (the degree
// of the number field an algebraic value lives in, a rational's size, an exponent): an operation
// whose exact result would pass it is computed in balls from the exact operands instead, so the
// same input gives the same output on every machine and nothing ordinary stalls. `:exact strict`
// lifts the budget (Limits::strict).
//
// This header does not include Calcium or Arb: the ca_t or arb_t lives in opaque storage and only
// number/*.cpp sees <calcium/...>. The Context owns the ca_ctx_t, the working precision of balls,
// the limits, and the fields that exact trigonometry shares.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "diag/events.hpp"
#include "number/form.hpp"

namespace qc::number {

// A failure of an exact operation the user asked for: division by zero, a square root of a
// negative number, a result past the limits. The message is user-facing, lower case.
class NumberError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Limits {
  // The budget: the largest degree of a number field that exact arithmetic works in (an estimate
  // made before each operation: the product of the degrees of the operands' generators). Past it
  // the result is a ball. Chosen by measurement (bench/bench_budget): see :help exact.
  long max_degree = 32;
  // No budget: every exact result is computed exactly however long it takes (:exact strict).
  bool strict = false;
  // Largest numerator or denominator of an exact rational, in bits (about 30,000 digits).
  long max_bits = 100'000;
  // Largest |n| for an exact power x^n.
  long max_exponent = 100'000;
  // Largest |n| for an exact power of an irrational x (of a quaternion with an irrational
  // component): (1+√2)^n has coefficients of about 1.3n bits, and printing a quaternion's took
  // about a second at n = 1000: past it the power is a ball.
  long max_irrational_exponent = 256;
  // Largest q for which sin, cos, tan of p·π/q are computed exactly under :exact strict (the
  // budget's degree decides otherwise; cos(π/q) has degree about q/2).
  long max_trig_denominator = 360;
  // Largest rational, in bits, whose square root is taken exactly unless it is a square (a larger
  // one would need its square factors: 0.6 s at 1660 bits, minutes past that): past it √x is a
  // ball.
  long max_sqrt_bits = 256;
};

struct TrigFields;  // number.cpp: the fields Q(cos(π/N)) that exact sin and cos live in

class Context {
 public:
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // The ca_ctx_struct*, for number/*.cpp only.
  void* raw() const { return ctx_; }
  TrigFields& trig_fields() const { return *trig_; }

  Limits limits;
  // The session's one channel for warnings and notes (diag/events.hpp): the number layer raises
  // one when a zero test the exact engine cannot decide is decided from a 4096-bit enclosure
  // instead (tests assert none is raised on the document's inputs), the algebra and the
  // built-ins theirs.
  diag::Events events;

  // The working precision of balls, from the significant digits a decimal shows: enough bits for
  // `digits` plus guard bits, so that a few operations' rounding never reaches a printed digit.
  void set_digits(int digits);
  long precision() const { return precision_; }
  static constexpr long k_guard_bits = 32;

 private:
  void* ctx_;
  TrigFields* trig_;
  long precision_ = 0;
};

class Number {
 public:
  // An empty Number has no value; it exists so that containers (Eigen) can default-construct.
  // Any arithmetic on it is a logic error.
  Number() = default;
  // A small integer that has no context yet: Eigen's Scalar(0) and Scalar(1). It takes the
  // context of the first number it meets in + − × ÷ or a comparison (two of them stay free
  // while the result is an integer); anything that needs a context of its own (printing, sqrt,
  // approx) is a logic error on it.
  explicit Number(long value);
  Number(const Number& other);
  Number(Number&& other) noexcept;
  Number& operator=(const Number& other);
  Number& operator=(Number&& other) noexcept;
  ~Number();

  static Number integer(Context& ctx, long value);
  static Number rational(Context& ctx, long num, long den);
  // A decimal literal as written: "12", "3.25", ".5", "1e-3", "2E+5". Always exact.
  static Number parse_decimal(Context& ctx, std::string_view text);
  // The same literal as the nearest double (approximate mode), without the exact detour.
  static Number parse_double(Context& ctx, std::string_view text);
  static Number pi(Context& ctx);
  // A ball of radius zero at the double's value.
  static Number approximate(Context& ctx, double value);

  bool empty() const { return ctx_ == nullptr && kind_ != Kind::free; }
  bool is_exact() const { return kind_ == Kind::exact || kind_ == Kind::free; }
  Context& context() const;

  // The same number in the same kind of context, zero and one.
  Number zero() const { return integer(context(), 0); }
  Number one() const { return integer(context(), 1); }

  Number operator-() const;
  Number& operator+=(const Number& rhs);
  Number& operator-=(const Number& rhs);
  Number& operator*=(const Number& rhs);
  Number& operator/=(const Number& rhs);
  friend Number operator+(Number a, const Number& b) { return a += b; }
  friend Number operator-(Number a, const Number& b) { return a -= b; }
  friend Number operator*(Number a, const Number& b) { return a *= b; }
  friend Number operator/(Number a, const Number& b) { return a /= b; }

  // -1, 0 or 1. Exact for exact values; a ball that contains 0 has sign 0: the tolerance of every
  // decision on approximate values is the ball's radius, about 2^-precision relative to the
  // operands (see :help exact).
  int sign() const;
  bool is_zero() const;
  bool is_one() const;
  // Exact comparison of exact values; with an approximate operand, the sign of the difference.
  friend int compare(const Number& a, const Number& b);
  friend bool operator==(const Number& a, const Number& b) { return compare(a, b) == 0; }

  // True when the value is an exact rational; then num/den give it (for small values).
  bool is_rational() const;
  // The exact integer value when it is an integer that fits in a long.
  bool to_long(long& out) const;
  // Nearest double (for exact values, correctly rounded from a 128-bit enclosure; for a ball, its
  // midpoint).
  double to_double() const;
  // The same value as a ball at the working precision.
  Number to_approximate() const;

  // The canonical symbolic form for printing: radicals first, then cos(pπ/q) or sin(pπ/q), then a
  // decimal with `digits` significant digits (for a ball, only the digits it guarantees).
  // `rationalize` prints √2/2 rather than the document's 1/√2.
  Form form(int digits, bool rationalize) const;
  // A decimal string with at most `digits` significant digits, all of them correct ("0.5",
  // "1.4142135623731", "-3e-20"; "0" for a ball around zero).
  std::string decimal(int digits) const;

  friend Number sqrt(const Number& x);
  friend Number sin(const Number& x);
  friend Number cos(const Number& x);
  friend Number tan(const Number& x);
  friend Number asin(const Number& x);
  friend Number acos(const Number& x);
  friend Number atan(const Number& x);
  friend Number atan2(const Number& y, const Number& x);
  friend Number abs(const Number& x);
  friend Number exp(const Number& x);
  friend Number log(const Number& x);
  // x^y: exact for an exact integer y, and for an exact rational y = p/q (an algebraic result)
  // when x ≥ 0 or q is odd ((-8)^(1/3) = -2); otherwise approximate. 0^negative is an error.
  friend Number pow(const Number& x, const Number& y);
  friend Number pow(const Number& x, long n);

 private:
  // free: the small integer of Number(long), a long in storage_, ctx_ null.
  enum class Kind : std::uint8_t { exact, approximate, free };
  long free_value() const;
  // Makes a free operand of a binary operation the other's kind of number: false when both are
  // free, so that the caller computes in longs.
  bool adopt_context(const Number& rhs, Number& holder, const Number*& operand);
  void* ca() { return storage_; }
  const void* ca() const { return storage_; }
  void init_exact(Context& ctx);
  void release();
  void init_ball(Context& ctx);
  void check_size() const;
  template <typename ExactOp, typename BallOp>
  Number& combine(const Number& rhs, ExactOp exact, BallOp ball);

  Context* ctx_ = nullptr;
  Kind kind_ = Kind::exact;
  // A ca_struct (40 bytes) or an arb_struct (48 bytes), by kind_.
  alignas(8) unsigned char storage_[48];

  friend class Inspector;
};

// The forms of a tuple's components, written alike: a component that is a rational multiple of an
// earlier one is written from that one's form (unit((1, 2, 3, 4)) is (1/√30, (2/√30, 3/√30,
// 4/√30))), and when one irrational component has no closed form, every irrational one prints as
// a decimal.
std::vector<Form> forms_alike(const std::vector<const Number*>& xs, int digits, bool rationalize);

// Namespace-scope declarations of the friends above, so that number::cos names them.
int compare(const Number& a, const Number& b);
Number sqrt(const Number& x);
Number sin(const Number& x);
Number cos(const Number& x);
Number tan(const Number& x);
Number asin(const Number& x);
Number acos(const Number& x);
Number atan(const Number& x);
Number atan2(const Number& y, const Number& x);
Number abs(const Number& x);
Number exp(const Number& x);
Number log(const Number& x);
Number pow(const Number& x, const Number& y);
Number pow(const Number& x, long n);

}  // namespace qc::number

namespace qc::number {
// "Calcium 0.4.1, FLINT 2.9.0", for --version.
std::string engine_version();
}  // namespace qc::number
