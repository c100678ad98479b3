// Private to src/number: the one header that includes Calcium, and the door from Number's opaque
// storage to its ca_t. Nothing outside src/number includes this file.
//
// It builds against either FLINT: from FLINT 3.0 on, Calcium, Arb and Antic are part of FLINT
// (one library, every header under <flint/>); before, Debian 12's FLINT 2.9 comes with Calcium 0.4
// (<calcium/…>), Arb 2.23 (<arb.h>) and Antic 0.2 (<antic/…>) apart. The functions quatcalc calls
// have the same names and arguments in both (cmake/Dependencies.cmake finds which one is there;
// scripts/check-flint3 builds against FLINT 3).
#pragma once

#include <cstddef>

#include <flint/flint.h>

#if __FLINT_RELEASE >= 30000
// fexpr.h first: qqbar.h declares its fexpr functions (qqbar_get_fexpr_formula, QQBAR_FORMULA_*)
// only when fexpr.h was read before it
#include <flint/fexpr.h>
#include <flint/fexpr_builtin.h>
#include <flint/qqbar.h>
#include <flint/acb.h>
#include <flint/arb.h>
#include <flint/ca.h>
#include <flint/fmpq.h>
#include <flint/fmpz_factor.h>  // in fmpz.h before FLINT 3
#include <flint/fmpz_mpoly_q.h>
#include <flint/nf.h>
#include <flint/nf_elem.h>
// Calcium's version is FLINT's own from FLINT 3 on, which has no calcium_version()
inline const char* calcium_version() { return flint_version; }
#else
// Calcium 0.4's inline functions assign flint_malloc's void* to typed pointers, which is C but
// not C++. While its headers are read, the allocators return a value that converts to any pointer
// type, so the headers compile as C++ under both g++ and clang without -fpermissive.
namespace qc::number::detail {
struct AnyPointer {
  void* p;
  template <typename T>
  operator T*() const {  // NOLINT(google-explicit-constructor): the point is the implicit conversion
    return static_cast<T*>(p);
  }
};
inline AnyPointer flint_malloc_any(std::size_t n) { return {flint_malloc(n)}; }
inline AnyPointer flint_realloc_any(void* p, std::size_t n) { return {flint_realloc(p, n)}; }
inline AnyPointer flint_calloc_any(std::size_t n, std::size_t size) { return {flint_calloc(n, size)}; }
}  // namespace qc::number::detail
#define flint_malloc ::qc::number::detail::flint_malloc_any
#define flint_realloc ::qc::number::detail::flint_realloc_any
#define flint_calloc ::qc::number::detail::flint_calloc_any
#include <calcium/ca.h>
#include <calcium/fexpr.h>
#include <calcium/fexpr_builtin.h>
#include <calcium/qqbar.h>
#include <calcium/fmpz_mpoly_q.h>
#undef flint_malloc
#undef flint_realloc
#undef flint_calloc
#include <antic/nf.h>
#include <antic/nf_elem.h>
#include <flint/fmpq.h>
#endif

#include "number/number.hpp"

namespace qc::number {

class Inspector {
 public:
  static ca_struct* ca(Number& x) { return static_cast<ca_struct*>(x.ca()); }
  static const ca_struct* ca(const Number& x) { return static_cast<const ca_struct*>(x.ca()); }
  static ca_ctx_struct* ctx(const Number& x) { return static_cast<ca_ctx_struct*>(x.context().raw()); }
  static arb_struct* ball(Number& x) { return reinterpret_cast<arb_struct*>(x.storage_); }
  static const arb_struct* ball(const Number& x) { return reinterpret_cast<const arb_struct*>(x.storage_); }
  // A fresh approximate Number (the ball 0 ± 0) in ctx.
  static Number blank_ball(Context& ctx) {
    Number n;
    n.init_ball(ctx);
    return n;
  }
  // A fresh exact Number (value 0) in ctx, ready for a ca_* call to write into.
  static Number blank(Context& ctx) {
    Number n;
    n.init_exact(ctx);
    return n;
  }
  static void checked(const Number& x) { x.check_size(); }
};

inline ca_ctx_struct* raw(Context& ctx) { return static_cast<ca_ctx_struct*>(ctx.raw()); }

// RAII holders for the FLINT and Calcium scratch values used in number/*.cpp.
struct Fmpq {
  fmpq_t v;
  Fmpq() { fmpq_init(v); }
  ~Fmpq() { fmpq_clear(v); }
  Fmpq(const Fmpq&) = delete;
  Fmpq& operator=(const Fmpq&) = delete;
};
struct Fmpz {
  fmpz_t v;
  Fmpz() { fmpz_init(v); }
  ~Fmpz() { fmpz_clear(v); }
  Fmpz(const Fmpz&) = delete;
  Fmpz& operator=(const Fmpz&) = delete;
};
struct Qqbar {
  qqbar_t v;
  Qqbar() { qqbar_init(v); }
  ~Qqbar() { qqbar_clear(v); }
  Qqbar(const Qqbar&) = delete;
  Qqbar& operator=(const Qqbar&) = delete;
};
struct Fexpr {
  fexpr_t v;
  Fexpr() { fexpr_init(v); }
  ~Fexpr() { fexpr_clear(v); }
  Fexpr(const Fexpr&) = delete;
  Fexpr& operator=(const Fexpr&) = delete;
};
struct Acb {
  acb_t v;
  Acb() { acb_init(v); }
  ~Acb() { acb_clear(v); }
  Acb(const Acb&) = delete;
  Acb& operator=(const Acb&) = delete;
};
struct Arb {
  arb_t v;
  Arb() { arb_init(v); }
  ~Arb() { arb_clear(v); }
  Arb(const Arb&) = delete;
  Arb& operator=(const Arb&) = delete;
};

std::string fmpz_to_string(const fmpz_t z);
// x as a ball with a relative accuracy of about `bits` (exact values are evaluated; a ball is
// copied, radius and all).
void to_ball(arb_t out, const Number& x, slong bits);
// The degree of the field an exact value lives in, as the budget estimates it: the product of
// its generators' degrees (1 for π, 2 for a square root; past every budget for another function).
double field_degree(const ca_struct* x);
// For an element of a field Q(cos(π/N)) of exact trigonometry: N, else 0.
long trig_order(const Number& x);
// For x in a field of trigonometry: the t with x = cos(tπ), t ∈ [0, 1], when there is one
// (proposed by the ball, checked exactly).
bool trig_field_acos(const Number& x, Fmpq& turns);
// The rational r with x = r·π, if there is one (x exact; 0 is 0·π).
bool as_pi_multiple(const Number& x, Fmpq& r);
// cos(kπ/N) in the field Q(cos(π/N)), written into out (a ca_t of x's context).
void trig_value(ca_t out, Context& ctx, long k, long n);
// Decimal text of an arb ball's midpoint with `digits` significant digits, in our style.
std::string arb_decimal(const arb_t x, int digits);
// Our style for a double: "%.{digits}g" with "e+" written "e" and no leading '+'.
std::string double_decimal(double x, int digits);

}  // namespace qc::number
