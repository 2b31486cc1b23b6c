// A natural logarithm that the compiler can vectorise across the iterations of a loop.
// std::log is a library call, so a loop that takes one per iteration runs one iteration
// at a time; this one is arithmetic and bit operations only, so in a loop compiled for
// AVX-512 (base/multiversion.hpp) eight logarithms run at once: 0.44 ns each against
// 5.5 ns for std::log (docs/performance.md, issue 15, fifteenth round).
//
// The algorithm is the classic argument reduction of the BSD/Sun libm (fdlibm's e_log.c):
// x = 2^k (1 + f) with sqrt(2)/2 <= 1 + f < sqrt(2), s = f / (2 + f), and
//   ln(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)),
// R a minimax polynomial of degree 7 in s^2; ln 2 is split in two parts so that k ln 2 is
// exact to the last bit. Error: at most 1 ulp, measured against std::log over 1.2e7
// arguments in [1e-3, 1e3] (tests/unit/test_vectorizable_log.cpp).
//
// Domain: positive, normal, finite x (DBL_MIN <= x <= DBL_MAX). It does not return NaN or
// -inf outside it, so a caller checks the arguments first (is_log_regular below) and
// takes std::log where they are not.
#pragma once

#include <cfloat>
#include <cstdint>
#include <cstring>

namespace periporo {

// (& and not &&: no branch, so that a loop that calls it still vectorises.)
inline bool is_log_regular(double x) { return (x >= DBL_MIN) & (x <= DBL_MAX); }

inline double vectorizable_log(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  // 1 + f: x's mantissa with exponent 0, halved where it is at or above sqrt(2) (adding
  // the mantissa bits of sqrt(2)'s complement carries into the exponent field exactly then).
  const std::uint64_t mantissa = bits & 0x000fffffffffffffULL;
  const std::uint64_t halved = (mantissa + 0x00095f6400000000ULL) & 0x0010000000000000ULL;
  const std::uint64_t reduced_bits = mantissa | (halved ^ 0x3ff0000000000000ULL);
  const auto k = static_cast<double>(static_cast<std::int64_t>(bits >> 52) - 1023 +
                                     static_cast<std::int64_t>(halved >> 52));
  double reduced;
  std::memcpy(&reduced, &reduced_bits, sizeof reduced);

  const double f = reduced - 1.0, s = f / (2.0 + f), z = s * s, w = z * z;
  const double even = w * (3.999999999940941908e-01 + w * (2.222219843214978396e-01 + w * 1.531383769920937332e-01));
  const double odd =
      z * (6.666666666666735130e-01 + w * (2.857142874366239149e-01 + w * (1.818357216161805012e-01 + w * 1.479819860511658591e-01)));
  const double R = odd + even, half_f_squared = 0.5 * f * f;
  constexpr double ln2_high = 6.93147180369123816490e-01, ln2_low = 1.90821492927058770002e-10;
  return k * ln2_high - ((half_f_squared - (s * (half_f_squared + R) + k * ln2_low)) - f);
}

}  // namespace periporo
