// The vectorisable logarithm (base/vectorizable_log.hpp) against the C library's, which
// is correctly rounded or within 1 ulp: the two may then differ by 1 ulp and no more
// (fdlibm's bound for its algorithm is below 1 ulp). Over the ranges a left Cauchy-Green
// tensor's principal values take (near 1 in an elastic step, a few decades in a
// large-deformation run) and over the whole normal range.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

#include "periporo/base/multiversion.hpp"
#include "periporo/base/vectorizable_log.hpp"

using namespace periporo;

namespace {

// |a - b| in units of the last place of b.
double ulps(double a, double b) { return std::abs(a - b) / std::abs(std::nextafter(b, INFINITY) - b); }

// A loop as the material's: compiled for the CPU's vector unit (with fused multiply-adds
// on x86-64-v3 and v4), which is how the plane-strain trial takes it.
PERIPORO_MULTIVERSION void logs(const std::vector<double>& x, std::vector<double>& y) {
  for (std::size_t n = 0; n < x.size(); ++n) y[n] = vectorizable_log(x[n]);
}

double worst_ulps(double low, double high, int count, unsigned seed, bool logarithmic) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(logarithmic ? std::log(low) : low, logarithmic ? std::log(high) : high);
  std::vector<double> x(static_cast<std::size_t>(count)), y(x.size());
  for (double& v : x) v = logarithmic ? std::exp(u(random)) : u(random);
  logs(x, y);
  double worst = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    worst = std::max(worst, ulps(y[n], std::log(x[n])));
    worst = std::max(worst, ulps(vectorizable_log(x[n]), std::log(x[n])));  // and one at a time
  }
  return worst;
}

}  // namespace

TEST_CASE("the vectorisable logarithm is within 1 ulp of std::log") {
  CHECK(worst_ulps(0.99, 1.01, 200000, 1, false) <= 1.0);  // an elastic step's stretches
  CHECK(worst_ulps(0.5, 2.0, 200000, 2, false) <= 1.0);    // both sides of the reduction at sqrt 2
  CHECK(worst_ulps(1e-3, 1e3, 200000, 3, true) <= 1.0);
  CHECK(worst_ulps(DBL_MIN, DBL_MAX, 200000, 4, true) <= 1.0);
}

TEST_CASE("the vectorisable logarithm is exact where the logarithm is") {
  CHECK(vectorizable_log(1.0) == 0.0);
  for (int k = -1022; k <= 1023; k += 73) CHECK(vectorizable_log(std::ldexp(1.0, k)) == std::log(std::ldexp(1.0, k)));
  // Near 1 the result keeps its relative accuracy (no cancellation in x - 1): against
  // log1p of x - 1, which is exact for x within a factor 2 of 1.
  for (double e : {1e-12, -1e-12, 1e-8, -1e-8, DBL_EPSILON, -DBL_EPSILON / 2}) {
    const double x = 1.0 + e, exact = std::log1p(x - 1.0);
    CHECK(ulps(vectorizable_log(x), std::log(x)) <= 1.0);
    CHECK(std::abs(vectorizable_log(x) - exact) <= 2 * DBL_EPSILON * std::abs(exact));
  }
}

TEST_CASE("the logarithm's domain check admits positive normal finite numbers only") {
  CHECK(is_log_regular(1.0));
  CHECK(is_log_regular(DBL_MIN));
  CHECK(is_log_regular(DBL_MAX));
  CHECK_FALSE(is_log_regular(0.0));
  CHECK_FALSE(is_log_regular(-1.0));
  CHECK_FALSE(is_log_regular(DBL_MIN / 2));  // subnormal
  CHECK_FALSE(is_log_regular(INFINITY));
  CHECK_FALSE(is_log_regular(NAN));
}
