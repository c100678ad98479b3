// The exact number type of quatcalc: a real number that is either exact (a Calcium ca_t: a
// rational, an algebraic number such as √2 or cos(π/8), or an expression in π) or approximate (an
// IEEE double, which is what approximate mode and transcendental results with no closed form use).
// Every operation says which it produced; an approximate operand makes the result approximate.
//
// This header does not include Calcium: the ca_t lives in opaque storage and only number/*.cpp
// sees <calcium/...>. The Context owns the ca_ctx_t, the limits that keep exact work bounded, and
// the count of decisions that had to be made numerically because Calcium answered "unknown".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "number/form.hpp"

namespace qc::number {

// A failure of an exact operation the user asked for: division by zero, a square root of a
// negative number, a result past the limits. The message is user-facing, lower case.
class NumberError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Limits {
  // Largest numerator or denominator of an exact rational, in bits (about 30,000 digits).
  long max_bits = 100'000;
  // Largest |n| for an exact power x^n.
  long max_exponent = 100'000;
  // Largest q for which sin, cos, tan of p·π/q are computed exactly (cos(π/q) has degree ~q/2).
  long max_trig_denominator = 360;
};

class Context {
 public:
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // The ca_ctx_struct*, for number/*.cpp only.
  void* raw() const { return ctx_; }

  Limits limits;
  // How many comparisons Calcium could not decide and we decided from a 512-bit enclosure; the
  // evaluator reads and resets it to tell the user.
  long numeric_decisions = 0;

 private:
  void* ctx_;
};

class Number {
 public:
  // An empty Number has no value; it exists so that containers (Eigen) can default-construct.
  // Any arithmetic on it is a logic error.
  Number() = default;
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
  static Number approximate(Context& ctx, double value);

  bool empty() const { return ctx_ == nullptr; }
  bool is_exact() const { return kind_ == Kind::exact; }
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

  // -1, 0 or 1. Exact where Calcium can decide; otherwise from a high-precision enclosure, and
  // counted in Context::numeric_decisions.
  int sign() const;
  // Cheaper than sign() == 0: no enclosure is computed when Calcium decides zero-ness itself.
  bool is_zero() const;
  bool is_one() const;
  // Exact comparison with the same fallback as sign(); an approximate operand compares as double.
  friend int compare(const Number& a, const Number& b);
  friend bool operator==(const Number& a, const Number& b) { return compare(a, b) == 0; }

  // True when the value is an exact rational; then num/den give it (for small values).
  bool is_rational() const;
  // The exact integer value when it is an integer that fits in a long.
  bool to_long(long& out) const;
  // Nearest double (for exact values, correctly rounded from a 128-bit enclosure).
  double to_double() const;
  // The same value as an approximate number.
  Number to_approximate() const;

  // The canonical symbolic form for printing: radicals first, then cos(pπ/q), then a decimal with
  // `digits` significant digits. `rationalize` prints √2/2 rather than the document's 1/√2.
  Form form(int digits, bool rationalize) const;
  // A decimal string with `digits` significant digits ("0.5", "1.4142135623731", "-3e-20").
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
  // x^y: exact for an exact integer y, and for an exact rational y = p/q (an algebraic result)
  // when x ≥ 0 or q is odd ((-8)^(1/3) = -2); otherwise approximate. 0^negative is an error.
  friend Number pow(const Number& x, const Number& y);
  friend Number pow(const Number& x, long n);

 private:
  enum class Kind : std::uint8_t { exact, approximate };
  void* ca() { return storage_; }
  const void* ca() const { return storage_; }
  void init_exact(Context& ctx);
  void release();
  void check_size() const;
  static Number from_double(Context& ctx, double value);
  template <typename ExactOp, typename ApproxOp>
  Number& combine(const Number& rhs, ExactOp exact, ApproxOp approx);

  Context* ctx_ = nullptr;
  Kind kind_ = Kind::exact;
  double approx_ = 0.0;
  alignas(8) unsigned char storage_[40];

  friend class Inspector;
};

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
Number pow(const Number& x, const Number& y);
Number pow(const Number& x, long n);

}  // namespace qc::number

namespace qc::number {
// "Calcium 0.4.1, FLINT 2.9.0", for --version.
std::string engine_version();
}  // namespace qc::number
