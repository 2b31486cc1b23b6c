// A stationary Gaussian random field of zero mean and unit variance, for the spatial
// variability of a soil property (docs/theory.md 6.5). Spectral representation (Shinozuka
// and Deodatis 1991): g(X) = sqrt(2/M) sum_m cos(k_m . X + phi_m), with the wave vectors
// k_m drawn from the spectral density of the correlation and the phases phi_m uniform on
// [0, 2 pi). Then E[g(X) g(X + tau)] = E[cos(k . tau)], the correlation itself (Bochner),
// exactly for every M; g tends to a Gaussian as M grows.
//
// The field is a function of the reference position alone, drawn from the seed alone: the
// same at every resolution and on any number of ranks, and not tied to a lattice.
#pragma once

#include <cstdint>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

enum class Correlation {
  markov,    // rho = exp(-2 |tau'|): rough realisations (Fenton and Griffiths' usual choice)
  gaussian,  // rho = exp(-pi |tau'|^2): smooth realisations
};

struct RandomFieldSpec {
  Correlation correlation = Correlation::markov;
  // Vanmarcke's scale of fluctuation theta per axis (the integral of the correlation
  // along it): tau'_a = tau_a / theta_a. Axes past the dimension are ignored.
  Vec3 scale_of_fluctuation = Vec3::Ones();
  int dimension = 2;
  int modes = 2000;  // M
  std::uint64_t seed = 1;
};

class GaussianRandomField {
 public:
  explicit GaussianRandomField(const RandomFieldSpec& spec);
  double operator()(const Vec3& X) const;
  // The correlation rho(tau) that the field's ensemble has.
  double correlation(const Vec3& lag) const;

 private:
  RandomFieldSpec spec_;
  std::vector<Vec3> wave_vector_;
  std::vector<double> phase_;
};

// A lognormal factor of mean 1 and coefficient of variation `cov` from a standard Gaussian
// value: exp(s g - s^2 / 2) with s^2 = ln(1 + cov^2).
double lognormal_factor(double gaussian, double cov);

}  // namespace periporo
