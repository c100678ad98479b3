// Figures for the number engine and the algebra core: ns per exact quaternion product and
// rotation with rational, √2 and √3 entries, and µs per printed value. Prints a table; asserts
// nothing. Run: build/bench/bench_core
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "algebra/algebra.hpp"
#include "print/scalar.hpp"

using namespace qc;
using algebra::Quaternion;
using number::Number;

namespace {

double time_ns(long iterations, const std::function<void()>& body) {
  body();  // warm caches (Calcium builds its fields on first use)
  auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < iterations; ++i) body();
  auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(iterations);
}

}  // namespace

int main() {
  auto t_ctx0 = std::chrono::steady_clock::now();
  number::Context ctx;
  auto t_ctx1 = std::chrono::steady_clock::now();
  std::printf("%-46s %12.1f us\n", "Calcium context set-up",
              std::chrono::duration<double, std::micro>(t_ctx1 - t_ctx0).count());

  auto r = [&](long p, long q) { return Number::rational(ctx, p, q); };
  Number s2 = sqrt(Number::integer(ctx, 2)), s3 = sqrt(Number::integer(ctx, 3));
  struct Case {
    const char* name;
    Quaternion p, q;
  } cases[] = {
      {"rational", Quaternion::from_components(r(1, 2), r(-3, 4), r(5, 7), r(2, 1)),
       Quaternion::from_components(r(3, 5), r(1, 3), r(-2, 9), r(7, 11))},
      {"Q(sqrt2)", Quaternion::from_components(s2 / r(2, 1), r(1, 2), r(0, 1), r(1, 2)),
       Quaternion::from_components(r(1, 3), s2, r(1, 1) + s2, r(-1, 2))},
      {"sqrt2 and sqrt3", Quaternion::from_components(s2 / r(2, 1), s3 / r(2, 1), r(0, 1), r(1, 2)),
       Quaternion::from_components(r(1, 3), s2, s3, r(-1, 2))},
  };
  auto x = algebra::make_vector(r(1, 1), r(2, 1), r(3, 1));
  for (auto& c : cases) {
    Quaternion out;
    double mul = time_ns(20000, [&] { out = c.p * c.q; });
    algebra::Vector3 y;
    double rot = time_ns(5000, [&] { y = algebra::rotate(c.p, x); });
    std::printf("%-46s %12.0f ns\n", (std::string("product, ") + c.name).c_str(), mul);
    std::printf("%-46s %12.0f ns\n", (std::string("rotation q x q^-1, ") + c.name).c_str(), rot);
  }
  struct Shown {
    const char* name;
    Number value;
  } shown[] = {
      {"print rational -355/113", r(-355, 113)},
      {"print quadratic surd (1+sqrt5)/4", (r(1, 1) + sqrt(Number::integer(ctx, 5))) / r(4, 1)},
      {"print cos(pi/4) (from qqbar)", cos(Number::pi(ctx) / r(4, 1))},
      {"print nested radical cos(pi/8)", cos(Number::pi(ctx) / r(8, 1))},
      {"print sqrt2+sqrt3 (two generators)", s2 + s3},
  };
  for (auto& s : shown) {
    std::string text;
    double ns = time_ns(200, [&] { text = print::format_scalar(s.value.form(15, false), {}); });
    std::printf("%-46s %12.2f us   %s\n", s.name, ns / 1000.0, text.c_str());
  }
}
