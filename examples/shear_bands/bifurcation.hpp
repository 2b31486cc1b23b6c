// The continuum prediction for example 1: a single material point on the plane-strain
// biaxial path of the specimen (confinement p0 on one in-plane axis, axial compression on
// the other), with the acoustic tensor checked after every step. Gives the axial strain at
// which a band first becomes possible and its inclination, independently of any
// discretisation.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>

#include "periporo/constitutive/loading_path.hpp"
#include "periporo/constitutive/localization.hpp"

namespace periporo::shear_bands {

struct BiaxialSample {
  double axial_log_strain = 0;  // compression negative
  double lateral_log_strain = 0;
  double axial_stress = 0;      // -tau_axial (Pa, compression positive)
  double min_determinant = 0;   // normalised min det Q (scan_in_plane)
  double band_angle_deg = 0;    // from the confining (minor principal stress) axis, current configuration
  double band_mode_second_order_work = 0;  // min_band_mode_second_order_work
};

// Platen displacement of a homogeneous specimen of the given height at this sample.
inline double platen_displacement(const BiaxialSample& s, double height = 2.0) {
  return height * (1 - std::exp(s.axial_log_strain));
}

// Band modes dF = g (x) N have second-order work g . Q(N) g: the least value over
// unit g and all normals, the smallest eigenvalue of the symmetric part of Q, over G.
// Zero at the onset of localisation (Q g = 0 there), negative beyond it.
inline double min_band_mode_second_order_work(const NominalTangent& A, double shear_modulus) {
  double best = std::numeric_limits<double>::infinity();
  for (double a = 0; a < std::numbers::pi; a += std::numbers::pi / 720) {
    const Eigen::Matrix2d Q = acoustic_tensor(A, a);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (Q + Q.transpose()), Eigen::EigenvaluesOnly);
    best = std::min(best, eig.eigenvalues()[0]);
  }
  return best / shear_modulus;
}

// Axial direction x, confinement on y, plane strain in z; `axial_strain` < 0. One
// sample per step.
inline std::vector<BiaxialSample> biaxial_localization(const ConstitutiveModel& material, double confinement,
                                                       double axial_strain, long steps) {
  MaterialPoint point(material);
  LoadingPath consolidation;
  consolidation.kind = LoadingPath::Kind::biaxial;
  consolidation.confining_stress = confinement;
  consolidation.steps = 0;
  run_loading_path(point, consolidation, [](long, const MaterialPoint&) {});
  std::vector<BiaxialSample> samples;
  const double start = std::log(point.deformation_gradient()(0, 0));
  for (long n = 1; n <= steps; ++n) {
    const MaterialPoint before = point;
    const double axial = start + (axial_strain - start) * double(n) / double(steps);
    point.mixed_step({false, true, false}, Vec3(axial, -confinement, 0.0));
    const NominalTangent A = nominal_tangent(before, point.deformation_gradient());
    const InPlaneLocalization loc = scan_in_plane(A, point.deformation_gradient(), material.elastic_moduli());
    samples.push_back({axial, std::log(point.deformation_gradient()(1, 1)), -point.kirchhoff_stress()(0, 0),
                       loc.min_determinant,
                       90.0 - std::abs(loc.band_angle_deg), min_band_mode_second_order_work(A, material.elastic_moduli().shear)});
  }
  return samples;
}

// An inclination theta from the confining axis in the current configuration of sample
// `s`, carried back to the reference configuration by its homogeneous stretches:
// tan theta_0 = tan theta lambda_lateral / lambda_axial.
inline double to_reference_inclination(const BiaxialSample& s, double theta_deg) {
  const double degree = std::numbers::pi / 180.0;
  return std::atan(std::tan(theta_deg * degree) * std::exp(s.lateral_log_strain - s.axial_log_strain)) / degree;
}

// The first sample at which a band can form, if any.
inline const BiaxialSample* first_bifurcation(const std::vector<BiaxialSample>& samples) {
  for (const auto& s : samples)
    if (s.min_determinant <= 0) return &s;
  return nullptr;
}

}  // namespace periporo::shear_bands
