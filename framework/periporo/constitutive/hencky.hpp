// Hencky (logarithmic) isotropic elasticity in principal form (docs/theory.md 4.1):
//   psi = K/2 eps_v^2 + mu |dev eps|^2,   tau_A = K eps_v + 2 mu (eps_A - eps_v/3),
// with eps_A = ln(lambda_A) the principal logarithmic strains of b = F F^T (or of b^e).
// Shared by the elastic material and the elastic part of the plasticity models.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>

#include "periporo/base/types.hpp"
#include "periporo/interfaces/constitutive_model.hpp"

namespace periporo::hencky {

// Principal decomposition of a symmetric positive definite left Cauchy-Green tensor.
struct Principal {
  Vec3 log_strain;  // eps_A = ln(lambda_A) = ln(b_A)/2
  Mat3 axes;        // columns n_A
};

namespace detail {
// Closed-form eigen-decomposition of the in-plane block of b when b13 = b23 = 0, the
// plane-strain case: two square roots instead of a general 3x3 solver.
inline Principal decompose_plane(const Mat3& b) {
  const double mean = 0.5 * (b(0, 0) + b(1, 1));
  const double half_diff = 0.5 * (b(0, 0) - b(1, 1));
  const double radius = std::sqrt(half_diff * half_diff + b(0, 1) * b(0, 1));
  const double major = mean + radius, minor = mean - radius;
  // Eigenvector of the major value from whichever row of (b - major 1) is better conditioned.
  Eigen::Vector2d v = half_diff >= 0 ? Eigen::Vector2d(radius + half_diff, b(0, 1))
                                     : Eigen::Vector2d(b(0, 1), radius - half_diff);
  const double length = v.norm();
  v = length > 0 ? Eigen::Vector2d(v / length) : Eigen::Vector2d(1.0, 0.0);
  Principal p;
  p.log_strain = 0.5 * Vec3(std::log(major), std::log(minor), std::log(b(2, 2)));
  p.axes << v.x(), -v.y(), 0.0, v.y(), v.x(), 0.0, 0.0, 0.0, 1.0;
  return p;
}
}  // namespace detail

// Eigen's closed-form 3x3 solver is fast but loses accuracy in the eigenvectors when two
// eigenvalues nearly coincide (an axisymmetric state, slightly rotated): the
// reconstruction error then reaches 1e-7 and, stored in b^e, it accumulates. The result
// is checked and, if the reconstruction is off by more than a few ulps, recomputed with
// the iterative (QL) solver, accurate to round-off.
inline Principal decompose(const Mat3& b) {
  if (b(0, 2) == 0.0 && b(1, 2) == 0.0) return detail::decompose_plane(b);
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(b);
  const Mat3 rebuilt = eig.eigenvectors() * eig.eigenvalues().asDiagonal() * eig.eigenvectors().transpose();
  if ((rebuilt - b).norm() > 1e-14 * b.norm()) eig.compute(b);
  Principal p;
  p.log_strain = 0.5 * eig.eigenvalues().array().log().matrix();
  p.axes = eig.eigenvectors();
  return p;
}

// (A multiplication by 1/3, not a division: this is on the dependent chain of every
// integration point's update.)
inline Vec3 principal_kirchhoff(const Vec3& eps, const ElasticModuli& e) {
  const double ev = eps.sum();
  return (e.bulk * ev - 2.0 * e.shear * ev * (1.0 / 3.0)) * Vec3::Ones() + 2.0 * e.shear * eps;
}

inline double energy(const Vec3& eps, const ElasticModuli& e) {
  const double ev = eps.sum();
  const Vec3 dev = eps - (ev / 3.0) * Vec3::Ones();
  return 0.5 * e.bulk * ev * ev + e.shear * dev.squaredNorm();
}

inline Mat3 assemble(const Vec3& principal, const Mat3& axes) {
  return axes * principal.asDiagonal() * axes.transpose();
}

// The elastic strain that carries a given Kirchhoff stress, the inverse of the law above
// (docs/theory.md 6.4): eps_A = p0/(3K) + (tau_A - p0)/(2 mu) on the principal axes of tau,
// p0 the mean of tau_A. Its b = sum exp(2 eps_A) n_A (x) n_A encodes an initial stress.
struct ElasticStrain {
  Vec3 log_strain;        // eps_A
  Vec3 principal_stress;  // tau_A
  Mat3 axes;
  Mat3 left_cauchy_green() const { return assemble((2.0 * log_strain).array().exp().matrix(), axes); }
};

inline ElasticStrain strain_of_stress(const Mat3& kirchhoff, const ElasticModuli& e) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (kirchhoff + kirchhoff.transpose()));
  ElasticStrain s;
  s.principal_stress = eig.eigenvalues();
  s.axes = eig.eigenvectors();
  const double p0 = s.principal_stress.mean();
  s.log_strain = Vec3::Constant(p0 / (3 * e.bulk)) + (s.principal_stress - Vec3::Constant(p0)) / (2 * e.shear);
  return s;
}

}  // namespace periporo::hencky
