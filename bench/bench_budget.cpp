// The figures behind the exact budget (Limits::max_degree): for rotations by p·π/N about two
// axes, whose cos θ/2 and sin θ/2 live in Q(cos(π/N)) of degree φ(2N)/2, the time to make the
// rotations, to multiply them, to rotate a point and to print a component, exactly (under
// :exact strict, so that the budget does not step in) and in balls of 15 digits. Prints a table;
// asserts nothing. Run: build/bench/bench_budget
#include <chrono>
#include <cstdio>
#include <functional>
#include <numeric>
#include <string>

#include "algebra/algebra.hpp"
#include "print/scalar.hpp"

using namespace qc;
using algebra::Quaternion;
using number::Number;

namespace {

double time_us(const std::function<void()>& body) {
  // the median-free minimum of a few runs, each long enough to measure
  double best = 1e300;
  for (int run = 0; run < 3; ++run) {
    long iterations = 0;
    auto t0 = std::chrono::steady_clock::now();
    auto t1 = t0;
    do {
      body();
      ++iterations;
      t1 = std::chrono::steady_clock::now();
    } while (std::chrono::duration<double>(t1 - t0).count() < 0.05);
    best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(iterations));
  }
  return best;
}

struct Row {
  double make, product, rotate, print;
};

Row measure(number::Context& ctx, long n, bool balls, bool slanted) {
  auto angle = [&](long p) {
    Number a = Number::pi(ctx) * Number::rational(ctx, p, n) * Number::integer(ctx, 2);  // θ = 2pπ/N
    return balls ? a.to_approximate() : a;
  };
  auto axis = [&](int i) {
    algebra::Vector3 v = algebra::zero_vector(ctx);
    v(i) = Number::integer(ctx, 1);
    return v;
  };
  Quaternion p, q, pq;
  Row r{};
  // about [1, 2, 3] the rotation has √14 beside cos(π/N): a field of two generators
  algebra::Vector3 first = slanted ? algebra::make_vector(Number::integer(ctx, 1), Number::integer(ctx, 2),
                                                          Number::integer(ctx, 3))
                                   : axis(2);
  r.make = time_us([&] { p = algebra::axis_angle(first, angle(n / 2 - 1)); }) +
           time_us([&] { q = algebra::axis_angle(axis(0), angle(1)); });
  r.product = time_us([&] { pq = p * q; });
  algebra::Vector3 x = algebra::make_vector(Number::integer(ctx, 1), Number::integer(ctx, 2), Number::integer(ctx, 3));
  r.rotate = time_us([&] { algebra::rotate(pq, x); });
  std::string text;
  r.print = time_us([&] { text = print::format_scalar(pq.scalar().form(15, false), {}); });
  return r;
}

// Euler's φ by counting (n is small here).
long phi(long n) {
  long count = 0;
  for (long k = 1; k <= n; ++k) count += std::gcd(k, n) == 1;
  return count;
}

}  // namespace

int main() {
  number::Context ctx;
  ctx.limits.strict = true;
  for (bool slanted : {false, true}) {
    std::printf("\nrotations by 2pπ/N about %s and x: µs per operation, exact in Q(cos(π/N)%s) and in 15-digit balls\n",
                slanted ? "[1, 2, 3]" : "z", slanted ? ", √14" : "");
    std::printf("%5s %7s | %10s %10s %10s %10s | %9s %9s\n", "N", "degree", "make", "product", "R(q, x)", "print",
                "ball prod", "ball R");
    for (long n : {8L, 12L, 16L, 20L, 24L, 36L, 40L, 48L, 60L, 72L, 90L, 120L, 180L, 240L, 360L}) {
      if (slanted && n > 120) break;  // past the budget, and Calcium's search for relations takes seconds
      Row e = measure(ctx, n, false, slanted);
      Row b = measure(ctx, n, true, slanted);
      long degree = phi(2 * n) / 2 * (slanted ? 2 : 1);
      std::printf("%5ld %7ld | %10.1f %10.1f %10.1f %10.1f | %9.2f %9.2f\n", n, degree, e.make, e.product, e.rotate,
                  e.print, b.product, b.rotate);
    }
  }
}
