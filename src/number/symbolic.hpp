// Private to src/number: symbolic values. A symbolic Number is an expanded polynomial in the
// symbols with exact coefficients (the coefficients are exact Numbers, so they may be anything
// Calcium holds: 1/2, √2, π, cos(π/8)), or a fraction of two such polynomials where a formula
// divided by a symbolic value.
//
// Why our own sparse polynomial rather than FLINT's: FLINT's multivariate polynomials
// (fmpz_mpoly, fmpq_mpoly, Calcium's fmpz_mpoly_q) have integer or rational coefficients, and a
// rotation's coefficients are 1/√2 or cos(π/8); Calcium's ca_t has no polynomial ring over itself
// in several variables. So the terms here hold Numbers, and FLINT does what it does well where
// the coefficients are rational: cancelling a fraction's common factor (fmpz_mpoly_q) and
// factoring (fmpz_mpoly_factor).
//
// Atoms. cos(X) and sin(X) of a symbolic X are two more variables c, s with the relation
// c² = 1 − s²; √X of a symbolic X is a variable r with r² = X; :assume unit q adds
// q₀² = 1 − q₁² − q₂² − q₃². Each relation rewrites the square of its own variable, in terms of
// the others, so the relations together are a Gröbner basis (their leading monomials, the squares
// of distinct variables, are pairwise coprime) and the reduced form is unique: a value is zero
// exactly when its reduced numerator is the zero polynomial.
//
// Order. Monomials are kept in degree-lexicographic order by declaration order of the symbols
// (the atoms come after the symbols they were made from), which is also the printed order.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "number/number.hpp"

namespace qc::number {

namespace sym {

using Var = std::uint32_t;

// x₀^e₀ x₁^e₁ …: (variable, exponent) pairs by variable, exponents positive.
struct Monomial {
  std::vector<std::pair<Var, std::uint32_t>> factors;
  std::uint32_t degree() const {
    std::uint32_t d = 0;
    for (const auto& f : factors) d += f.second;
    return d;
  }
  std::uint32_t exponent(Var v) const {
    for (const auto& f : factors)
      if (f.first == v) return f.second;
    return 0;
  }
  bool empty() const { return factors.empty(); }
  friend bool operator==(const Monomial& a, const Monomial& b) { return a.factors == b.factors; }
};

// Degree-lexicographic: a higher degree first, then the larger exponent of the first variable
// (in declaration order) where they differ. Returns true when a comes before b.
bool before(const Monomial& a, const Monomial& b);
Monomial times(const Monomial& a, const Monomial& b);

struct Before {
  bool operator()(const Monomial& a, const Monomial& b) const { return before(a, b); }
};

struct Term {
  Monomial m;
  Number c;  // exact and nonzero
};

// Terms in the printed order (Before), like terms collected, no zero coefficient.
struct Poly {
  std::vector<Term> terms;
  bool is_zero() const { return terms.empty(); }
  bool is_constant() const { return terms.empty() || (terms.size() == 1 && terms[0].m.empty()); }
};

struct Fraction {
  Poly num;
  Poly den;  // never zero; the constant 1 when the value is a polynomial
};

// The factors factor() found, for printing only: content · Π fᵢ^eᵢ over Π gⱼ^kⱼ.
struct Factored {
  Number content;
  std::vector<std::pair<Poly, long>> num, den;
};

}  // namespace sym

// What a symbolic Number points to: shared by its copies, never changed after it is made.
struct Symbolic {
  int refs = 1;
  sym::Fraction value;
  bool expanded = false;                   // expand(x): print multiplied out
  std::optional<sym::Factored> factored;   // factor(x): print as this product
};

enum class VarKind { declared, cos, sin, sqrt };

struct VarInfo {
  VarKind kind = VarKind::declared;
  std::string name;       // declared: the name as written (θ, v); atoms: empty
  std::string subscript;  // declared: "1" for v₁, or empty
  std::shared_ptr<const sym::Fraction> arg;  // atoms: the angle, the radicand
  // x² = rule, when there is a relation that eliminates x's square
  std::optional<sym::Poly> rule;
  bool assumed = false;  // the rule is an :assume, not a fact
};

// Declared symbols have the ids 0, 1, … in declaration order; atoms k_atom_base, … in the order
// they were made, so that in a term the declared symbols come first (x sin(θ/2)).
inline constexpr sym::Var k_atom_base = 1u << 24;

struct Symbols {
  std::vector<VarInfo> declared;
  std::vector<VarInfo> atoms;
  std::map<std::string, sym::Var> by_name;  // name + '\x01' + subscript → id
  VarInfo& info(sym::Var v) { return v >= k_atom_base ? atoms[v - k_atom_base] : declared[v]; }
  const VarInfo& info(sym::Var v) const { return v >= k_atom_base ? atoms[v - k_atom_base] : declared[v]; }
  bool any_rule = false;
};

// The door between Number's opaque storage and its Symbolic.
class SymbolicAccess {
 public:
  static const Symbolic& get(const Number& x) { return **reinterpret_cast<Symbolic* const*>(x.storage_); }
  static Number make(Context& ctx, Symbolic* s);
  static void retain(const Number& x) { ++(*reinterpret_cast<Symbolic* const*>(x.storage_))->refs; }
  static void release(Number& x);
};

// The symbolic value of x: a symbolic Number's own fraction, an exact number as a constant. A
// ball is an error (symbols take exact coefficients).
sym::Fraction as_fraction(const Number& x);
// The Number of a fraction: an exact Number when it is free of symbols. Reduces and normalises.
Number from_fraction(Context& ctx, sym::Fraction f);

// Arithmetic of symbolic values, for Number's operators.
Number symbolic_add(const Number& a, const Number& b, bool subtract);
Number symbolic_mul(const Number& a, const Number& b);
Number symbolic_div(const Number& a, const Number& b);
Number symbolic_neg(const Number& a);
bool symbolic_equal(const Number& a, const Number& b);
Number symbolic_pow(const Number& x, long n);
Number symbolic_sqrt(const Number& x);
Number symbolic_trig(const Number& x, bool sine);
// The error for an operation that needs a number: "needs numbers: q₀ is a symbol".
[[noreturn]] void needs_numbers(const Number& x);
Form symbolic_form(const Number& x, int digits, bool rationalize);

}  // namespace qc::number
