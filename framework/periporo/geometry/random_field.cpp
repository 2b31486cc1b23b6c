#include "periporo/geometry/random_field.hpp"

#include <cmath>
#include <random>

namespace periporo {

namespace {

constexpr double pi = 3.14159265358979323846;

// Uniform on (0, 1) and standard normal variates from the 64-bit Mersenne twister, whose
// output sequence the C++ standard fixes: std::normal_distribution is not fixed, and the
// field must be the same with every standard library.
class Variates {
 public:
  explicit Variates(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }
  double normal() {  // Box-Muller, one of the pair
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    return r * std::cos(2.0 * pi * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

// A wave vector in the scaled coordinates tau' = tau / theta, drawn from the spectral
// density of the correlation: the characteristic function of the distribution of k' must
// be rho(tau').
// - Markov, exp(-2 |tau'|): the multivariate Cauchy of scale 2, k' = 2 z / |w| with z, w
//   standard normal (the multivariate t with one degree of freedom; its characteristic
//   function is exp(-2 |tau'|) in every dimension).
// - Gaussian, exp(-pi |tau'|^2): k' normal with variance 2 pi per axis.
Vec3 scaled_wave_vector(Correlation c, int dimension, Variates& v) {
  Vec3 z = Vec3::Zero();
  for (int a = 0; a < dimension; ++a) z[a] = v.normal();
  if (c == Correlation::gaussian) return std::sqrt(2.0 * pi) * z;
  return (2.0 / std::abs(v.normal())) * z;
}

}  // namespace

GaussianRandomField::GaussianRandomField(const RandomFieldSpec& spec) : spec_(spec) {
  Variates v(spec.seed);
  wave_vector_.reserve(static_cast<std::size_t>(spec.modes));
  phase_.reserve(static_cast<std::size_t>(spec.modes));
  for (int m = 0; m < spec.modes; ++m) {
    Vec3 k = scaled_wave_vector(spec.correlation, spec.dimension, v);
    for (int a = 0; a < spec.dimension; ++a) k[a] /= spec.scale_of_fluctuation[a];  // k . tau = k' . tau'
    wave_vector_.push_back(k);
    phase_.push_back(2.0 * pi * v.uniform());
  }
}

double GaussianRandomField::operator()(const Vec3& X) const {
  double sum = 0;
  for (std::size_t m = 0; m < phase_.size(); ++m) sum += std::cos(wave_vector_[m].dot(X) + phase_[m]);
  return std::sqrt(2.0 / static_cast<double>(phase_.size())) * sum;
}

double GaussianRandomField::correlation(const Vec3& lag) const {
  double r2 = 0;
  for (int a = 0; a < spec_.dimension; ++a) r2 += std::pow(lag[a] / spec_.scale_of_fluctuation[a], 2);
  return spec_.correlation == Correlation::gaussian ? std::exp(-pi * r2) : std::exp(-2.0 * std::sqrt(r2));
}

double lognormal_factor(double gaussian, double cov) {
  const double s2 = std::log1p(cov * cov);
  return std::exp(std::sqrt(s2) * gaussian - 0.5 * s2);
}

}  // namespace periporo
