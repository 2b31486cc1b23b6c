// The Gaussian random field of the strength variability (docs/theory.md 6.5) against the
// correlation it must have, computed here from its definition; its one-point law; the
// lognormal factor's mean and coefficient of variation; reproducibility.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "periporo/geometry/random_field.hpp"

using namespace periporo;

namespace {

// Vanmarcke's scale of fluctuation theta is the integral of rho along an axis: the
// Markov rho = exp(-2 |t|/theta) and the Gaussian rho = exp(-pi (t/theta)^2) both
// integrate to theta. Anisotropic: t scaled by theta axis by axis.
double expected_correlation(Correlation c, const Vec3& lag, const Vec3& theta, int dimension) {
  double r2 = 0;
  for (int a = 0; a < dimension; ++a) r2 += std::pow(lag[a] / theta[a], 2);
  return c == Correlation::markov ? std::exp(-2 * std::sqrt(r2)) : std::exp(-std::numbers::pi * r2);
}

struct Moments {
  double mean = 0, product = 0;  // of g(X), of g(X) g(X + lag)
  double below = 0;              // fraction with g < -1.645 (5 % of a standard normal)
};

// Ensemble averages over seeds and over base points far apart (each pair of base points
// 100 scales apart: nearly independent samples within a realisation).
Moments ensemble(RandomFieldSpec spec, const Vec3& lag, int seeds = 300, int bases = 20) {
  Moments m;
  double n = 0;
  for (int s = 0; s < seeds; ++s) {
    spec.seed = static_cast<std::uint64_t>(1000 + s);
    const GaussianRandomField g(spec);
    for (int b = 0; b < bases; ++b) {
      const Vec3 X = 100.0 * b * spec.scale_of_fluctuation.cwiseProduct(Vec3(1, 0.7, 0.4));
      const double here = g(X);
      m.mean += here;
      m.product += here * g(X + lag);
      m.below += here < -1.645 ? 1 : 0;
      n += 1;
    }
  }
  m.mean /= n;
  m.product /= n;
  m.below /= n;
  return m;
}

}  // namespace

TEST_CASE("the random field has the prescribed anisotropic correlation, zero mean and unit variance") {
  // 6000 samples per lag: the standard error of a correlation estimate is at most
  // sqrt((1 + rho^2) / 6000) = 0.018; the tolerance 0.06 is over three of them.
  for (const Correlation c : {Correlation::markov, Correlation::gaussian}) {
    for (const int dimension : {2, 3}) {
      RandomFieldSpec spec;
      spec.correlation = c;
      spec.dimension = dimension;
      spec.modes = 200;  // the correlation is exact in the ensemble for any number of modes
      spec.scale_of_fluctuation = Vec3(8, dimension == 2 ? 2 : 5, 2);
      const std::vector<Vec3> lags = {Vec3::Zero(),   Vec3(2, 0, 0),   Vec3(4, 0, 0),  Vec3(8, 0, 0),
                                      Vec3(0, 0.5, 0), Vec3(0, 1.5, 0), Vec3(0, 0, 1), Vec3(3, 0.5, 0.5)};
      for (const Vec3& lag : lags) {
        if (dimension == 2 && lag[2] != 0) continue;
        const Moments m = ensemble(spec, lag);
        const double rho = expected_correlation(c, lag, spec.scale_of_fluctuation, dimension);
        INFO((c == Correlation::markov ? "markov" : "gaussian") << ", " << dimension << "D, lag " << lag.transpose()
                                                                 << ": rho " << rho << ", sampled " << m.product);
        CHECK(m.product == Approx(rho).margin(0.06));
        CHECK(std::abs(m.mean) < 0.05);
        // the one-point law: a standard normal's lower 5 % tail (binomial error 0.003)
        CHECK(m.below == Approx(0.05).margin(0.012));
      }
    }
  }
}

TEST_CASE("the field's own correlation is the prescribed one") {
  RandomFieldSpec spec;
  spec.scale_of_fluctuation = Vec3(10, 1, 1);
  for (const Correlation c : {Correlation::markov, Correlation::gaussian}) {
    spec.correlation = c;
    const GaussianRandomField g(spec);
    for (const Vec3& lag : {Vec3(0, 0, 0), Vec3(5, 0, 0), Vec3(0, 0.3, 0), Vec3(4, 0.2, 7)})
      CHECK(g.correlation(lag) == Approx(expected_correlation(c, lag, spec.scale_of_fluctuation, 2)).epsilon(1e-14));
  }
}

TEST_CASE("the lognormal factor has mean 1 and the prescribed coefficient of variation") {
  // E[exp(s g - s^2/2)] = 1 and Var = exp(s^2) - 1 = cov^2 for g standard normal: sampled
  // here with the field's own values at 20 000 points 100 scales apart (one realisation,
  // nearly independent samples; standard error of the COV about 0.3 / sqrt(2 * 20000)).
  RandomFieldSpec spec;
  spec.scale_of_fluctuation = Vec3(1, 1, 1);
  spec.seed = 7;
  const GaussianRandomField g(spec);
  for (const double cov : {0.1, 0.3}) {
    double sum = 0, sum2 = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double f = lognormal_factor(g(Vec3(100.0 * k, 37.0 * (k % 11), 0)), cov);
      REQUIRE(f > 0);
      sum += f;
      sum2 += f * f;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    INFO("cov " << cov << ": mean " << mean << ", sampled cov " << sd / mean);
    CHECK(mean == Approx(1).margin(0.01));
    CHECK(sd / mean == Approx(cov).margin(0.1 * cov));
  }
  CHECK(lognormal_factor(0.0, 0.2) == Approx(std::exp(-0.5 * std::log(1.04))).epsilon(1e-14));  // the median
}

TEST_CASE("a realisation is a function of the seed and the position alone") {
  RandomFieldSpec spec;
  spec.scale_of_fluctuation = Vec3(50, 2.5, 1);
  spec.seed = 3;
  const GaussianRandomField a(spec), b(spec);
  spec.seed = 4;
  const GaussianRandomField other(spec);
  const Vec3 X(123.4, 5.6, 0);
  const double first = a(X);
  (void)a(Vec3(1, 2, 0));  // no state between calls
  CHECK(a(X) == first);
  CHECK(b(X) == first);
  CHECK(other(X) != first);
  // Nearby points of a smooth (Gaussian) field are close, far ones are not related.
  spec.correlation = Correlation::gaussian;
  const GaussianRandomField smooth(spec);
  CHECK(std::abs(smooth(X + Vec3(0.5, 0.01, 0)) - smooth(X)) < 0.2);
}
