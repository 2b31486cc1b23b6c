// Hencky (logarithmic) isotropic elasticity in principal form (numerics.md 3.1):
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

inline Principal decompose(const Mat3& b) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(b);
  Principal p;
  p.log_strain = 0.5 * eig.eigenvalues().array().log().matrix();
  p.axes = eig.eigenvectors();
  return p;
}

inline Vec3 principal_kirchhoff(const Vec3& eps, const ElasticModuli& e) {
  const double ev = eps.sum();
  return (e.bulk * ev - 2.0 * e.shear * ev / 3.0) * Vec3::Ones() + 2.0 * e.shear * eps;
}

inline double energy(const Vec3& eps, const ElasticModuli& e) {
  const double ev = eps.sum();
  const Vec3 dev = eps - (ev / 3.0) * Vec3::Ones();
  return 0.5 * e.bulk * ev * ev + e.shear * dev.squaredNorm();
}

inline Mat3 assemble(const Vec3& principal, const Mat3& axes) {
  return axes * principal.asDiagonal() * axes.transpose();
}

}  // namespace periporo::hencky
