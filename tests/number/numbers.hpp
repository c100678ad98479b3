// The fixture of the number-engine tests: a Context and short constructors for exact values.
#pragma once

#include <string_view>

#include "number/number.hpp"

namespace qc::test {

using qc::number::Context;
using qc::number::Number;
using qc::number::NumberError;

struct Numbers {
  Context ctx;
  Number n(long value) { return Number::integer(ctx, value); }
  Number q(long num, long den) { return Number::rational(ctx, num, den); }
  Number dec(std::string_view text) { return Number::parse_decimal(ctx, text); }
  Number pi() { return Number::pi(ctx); }
  // p·π/q
  Number pi_times(long p, long q) { return Number::pi(ctx) * Number::rational(ctx, p, q); }
};

}  // namespace qc::test
