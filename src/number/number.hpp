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
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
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

// An operation that needs a number (a sign, a branch, a decimal) met a symbol: "needs numbers: q₀
// is a symbol". The evaluator puts the name of what needed it in front ("euler needs numbers: …").
class SymbolicError : public NumberError {
 public:
  explicit SymbolicError(std::string detail) : NumberError("this " + detail), detail_(std::move(detail)) {}
  // "needs numbers: q₀ is a symbol", to follow the name of what needed it
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

struct Symbols;  // symbolic.hpp: the symbols of a context, their atoms and the relations among them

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
  // Largest product of the operands' term counts for exact arithmetic in a field with π or other
  // transcendental generators (its elements are fractions of polynomials in them, which squaring
  // doubles): past it the result is a ball. π adds no algebraic degree, so without this bound
  // ((π, [1, √2, √3]) / (π+√3, [π, √7, √5]))^255 worked for 23 s in exact polynomials in π.
  long max_generic_terms = 1024;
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
  Symbols& symbols() const { return *symbols_; }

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
  Symbols* symbols_;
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

  // A symbol declared by `sym NAME` (the same symbol each time for one name in one context): the
  // polynomial NAME. `subscript` is a decimal index written below the name (v₁), or empty.
  static Number symbol(Context& ctx, std::string_view name, std::string_view subscript = {});

  bool empty() const { return ctx_ == nullptr && kind_ != Kind::free; }
  // Exact numbers, free integers and symbolic values (whose coefficients are exact) are exact;
  // balls are not.
  bool is_exact() const { return kind_ != Kind::approximate; }
  // A value with symbols in it: a polynomial in the symbols, or a fraction of two, with exact
  // coefficients (symbolic.hpp). A symbolic result free of symbols is an exact number again.
  bool is_symbolic() const { return kind_ == Kind::symbolic; }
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
  // Equality: of numbers, compare(a, b) == 0; of symbolic values, identity as rational functions
  // (modulo the relations in force: cos² + sin² = 1, (√x)² = x, the :assume'd norms).
  friend bool operator==(const Number& a, const Number& b);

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
  enum class Kind : std::uint8_t { exact, approximate, symbolic, free };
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
  // A ca_struct (40 bytes), an arb_struct (48 bytes) or a pointer to a shared, immutable
  // symbolic value (symbolic.hpp), by kind_.
  alignas(8) unsigned char storage_[48];

  friend class Inspector;
  friend class SymbolicAccess;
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
bool operator==(const Number& a, const Number& b);

// ---- symbolic values (symbolic.cpp) ----

// x with each symbol of `bindings` (pairs of a symbol and its value) replaced, and evaluated: an
// atom such as cos(θ/2) is computed again from its argument. The value may be symbolic itself.
Number substitute(const Number& x, const std::vector<std::pair<Number, Number>>& bindings);
// The coefficient of symbol^power in x, the other symbols kept (x a polynomial, or a fraction
// whose denominator is free of the symbol).
Number coefficient(const Number& x, const Number& symbol, long power);
// x printed multiplied out (no common factor in front of parentheses).
Number expanded(const Number& x);
// x printed as a product of irreducible factors over the rationals (where its coefficients are
// rational), numerator and denominator apart.
Number factored(const Number& x);
// The form of the vector (x, y, z) in the names of vector symbols, when its components are one
// expression linear in them, taken at the indices 1, 2, 3 (x₁ + T₁, x₂ + T₂, x₃ + T₃ is x + T,
// (a v₁, a v₂, a v₃) is a v): the lecture writes (1, 0, 0, x + T). Not for expand(v).
std::optional<Form> vector_form(const Number& x, const Number& y, const Number& z, int digits, bool rationalize);
// The symbols and atoms in x, as written ("q₀", "cos(θ/2)"), in their order.
std::vector<std::string> symbol_names(const Number& x);
// Adds the relation x₁² + … + xₙ² = 1 (:assume unit q) to the reduction: the first of the
// symbols, which must be distinct declared symbols without such a relation yet, is eliminated
// in its square. Returns false (and adds nothing) when it cannot be added.
bool assume_unit(Context& ctx, const std::vector<Number>& symbols);
// Removes every :assume'd relation (values computed under them keep their form).
void clear_assumptions(Context& ctx);

}  // namespace qc::number

namespace qc::number {
// "Calcium 0.4.1, FLINT 2.9.0", for --version.
std::string engine_version();
}  // namespace qc::number
