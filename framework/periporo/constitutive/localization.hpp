// Loss of ellipticity of a material's incremental response (Rudnicki & Rice 1975; Rice
// 1976 for finite strain): a planar band with reference normal N can form when the
// acoustic tensor Q_ik(N) = N_J A_iJkL N_L of the nominal tangent A = dP/dF is singular.
// This is the local, continuum prediction of when and at what inclination a shear band
// can appear; a discretisation that resolves the band should localise no earlier, and
// along the same direction. Works for any ConstitutiveModel: the tangent is the
// algorithmic one of the step, by central differences of the model's own update.
#pragma once

#include <Eigen/Core>

#include "periporo/constitutive/material_point.hpp"

namespace periporo {

// A_{(3i+J),(3k+L)} = dP_iJ / dF_kL.
using NominalTangent = Eigen::Matrix<double, 9, 9>;

// Tangent of the step from `before` (the committed state at the start of the step) to
// F_new, by central differences with relative perturbation `perturbation`.
NominalTangent nominal_tangent(const MaterialPoint& before, const Mat3& F_new, double dt = 1.0,
                               double perturbation = 1e-7);

// The in-plane (x, y) acoustic tensor Q_ik = N_J A_iJkL N_L for the reference normal
// N = (cos a, sin a), and its determinant.
Eigen::Matrix2d acoustic_tensor(const NominalTangent& A, double normal_angle);
double acoustic_determinant(const NominalTangent& A, double normal_angle);

struct InPlaneLocalization {
  // min over N of det Q(N), divided by (K + 4G/3) G, the elastic value at F = 1: about 1
  // for an elastic material, <= 0 once a band can form.
  double min_determinant = 0;
  double normal_angle_deg = 0;  // reference normal of the minimiser, from the x axis, in [0, 180)
  // Inclination of the band (the material line normal to N, mapped by F) from the x axis
  // in the current configuration, in (-90, 90].
  double band_angle_deg = 0;
  // The same band in the reference configuration (the line normal to N), from the x axis.
  double reference_band_angle_deg = 0;
};

// Scans the in-plane normals in steps of `step_deg` and refines the minimum.
InPlaneLocalization scan_in_plane(const NominalTangent& A, const Mat3& F, const ElasticModuli& elastic,
                                  double step_deg = 0.5);

}  // namespace periporo
