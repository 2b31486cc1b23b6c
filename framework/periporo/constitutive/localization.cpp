#include "periporo/constitutive/localization.hpp"

#include <cmath>
#include <numbers>

namespace periporo {

NominalTangent nominal_tangent(const MaterialPoint& before, const Mat3& F_new, double dt, double perturbation) {
  NominalTangent A;
  const double h = perturbation * std::max(1.0, F_new.norm());
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      Mat3 plus = F_new, minus = F_new;
      plus(k, L) += h;
      minus(k, L) -= h;
      const Mat3 dP = (before.probe(plus, dt) - before.probe(minus, dt)) / (2 * h);
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J) A(3 * i + J, 3 * k + L) = dP(i, J);
    }
  return A;
}

Eigen::Matrix2d acoustic_tensor(const NominalTangent& A, double normal_angle) {
  const double N[2] = {std::cos(normal_angle), std::sin(normal_angle)};
  Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      for (int J = 0; J < 2; ++J)
        for (int L = 0; L < 2; ++L) Q(i, k) += N[J] * A(3 * i + J, 3 * k + L) * N[L];
  return Q;
}

double acoustic_determinant(const NominalTangent& A, double normal_angle) {
  return acoustic_tensor(A, normal_angle).determinant();
}

InPlaneLocalization scan_in_plane(const NominalTangent& A, const Mat3& F, const ElasticModuli& elastic,
                                  double step_deg) {
  const double degree = std::numbers::pi / 180.0;
  double best_angle = 0, best = acoustic_determinant(A, 0.0);
  for (double a = step_deg; a < 180.0; a += step_deg) {
    const double d = acoustic_determinant(A, a * degree);
    if (d < best) {
      best = d;
      best_angle = a;
    }
  }
  // Golden-section refinement within one scan step either side.
  double lo = (best_angle - step_deg) * degree, hi = (best_angle + step_deg) * degree;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (acoustic_determinant(A, a) < acoustic_determinant(A, b)) hi = b;
    else lo = a;
  }
  const double angle = 0.5 * (lo + hi);
  InPlaneLocalization out;
  out.min_determinant = std::min(best, acoustic_determinant(A, angle)) / (elastic.p_wave() * elastic.shear);
  const double normal_deg = std::fmod(angle / degree + 360.0, 180.0);
  out.normal_angle_deg = normal_deg;
  // The band is the material line normal to N; F carries it to the current configuration.
  const Vec3 reference(-std::sin(normal_deg * degree), std::cos(normal_deg * degree), 0.0);
  auto inclination = [&](const Vec3& along) {
    double band = std::atan2(along.y(), along.x()) / degree;
    if (band > 90.0) band -= 180.0;
    if (band <= -90.0) band += 180.0;
    return band;
  };
  out.band_angle_deg = inclination(F * reference);
  out.reference_band_angle_deg = inclination(reference);
  return out;
}

}  // namespace periporo
