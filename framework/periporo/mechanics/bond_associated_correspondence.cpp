#include "periporo/mechanics/bond_associated_correspondence.hpp"

#include <cstdio>
#include <utility>

#include "periporo/discretization/consistent_bond_weights.hpp"

#include "periporo/mechanics/bond_associated_force.hpp"
#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

BondAssociatedCorrespondence::BondAssociatedCorrespondence(const Parameters& p)
    : volume_(p.string("volume") == "points" ? BondVolume::points : BondVolume::bond),
      weights_(p.string("weights") == "consistent" ? Weights::consistent : Weights::shares) {
  if (weights_ == Weights::consistent && volume_ == BondVolume::points)
    p.fail("weights",
           "\"consistent\" needs volume=\"bond\": with the volume from the points the force flows through the "
           "ends' average gradient too, and no positive weights consistent for both were found "
           "(docs/theory.md 3.7)");
}

ParameterSchema BondAssociatedCorrespondence::schema() {
  ParameterSchema s;
  s.choice("volume", {"bond", "points"},
           "Where a bond's volume change comes from: bond, its own F_b; points, the average of its ends' "
           "F (det Fbar) with only the isochoric part from the bond (selective variant, for nearly "
           "incompressible or non-dilatant plastic flow; docs/theory.md 3.3).")
      .default_value("bond");
  s.choice("weights", {"shares", "consistent"},
           "The bonds' integration weights c_b: shares, the ends' shares V_i w_ij / n_i + V_j w_ji / n_j "
           "(linearly consistent inside a regular lattice only); consistent, the positive weights closest to "
           "them for which a uniform stress leaves no force at interior points of any point cloud (computed "
           "once at set-up; for jittered or imported points; docs/theory.md 3.7).")
      .default_value("shares");
  return s;
}

const char* BondAssociatedCorrespondence::summary() {
  return "One deformation gradient, stress and material state per bond (Breitzman-Dayal bond gradient); no "
         "zero-energy modes, no stabilization.";
}

void BondAssociatedCorrespondence::prepare(Model& m) const {
  m.bond_integration = make_bond_integration(m.bonds, m.material_of, m.volume);
  const auto& b = m.bond_integration;
  for (auto& mat : m.materials) mat.integration_points.clear();
  for (Size q = 0; q < b.size(); ++q)
    m.materials[static_cast<Size>(b.material[q])].integration_points.push_back(static_cast<Index>(q));
  make_weights(m);
}

void BondAssociatedCorrespondence::make_weights(Model& m) const {
  if (weights_ != Weights::consistent) return;
  auto& b = m.bond_integration;
  const ConsistencyReport r = make_consistent_bond_weights(b, m.bonds, m.reference_position, m.shape_tensor_inverse,
                                                           m.volume, m.dimension, m.horizon);
  char line[400];
  std::snprintf(line, sizeof line,
                "consistent: %zu interior points, residual %.2g -> %.2g in %d Newton and %zu CG steps, c_b / c0_b "
                "in [%.3g, %.3g]",
                r.interior_points, r.residual_before, r.residual_after, r.newton_steps, r.conjugate_gradient_steps,
                r.smallest_factor, r.largest_factor);
  b.weight_report = line;
}

void BondAssociatedCorrespondence::reference_changed(Model& m) const { make_weights(m); }

void BondAssociatedCorrespondence::bonds_changed(Model& m) const {
  compute_bond_weights(m.bond_integration, m.bonds, m.volume);
}

void BondAssociatedCorrespondence::compute_kinematics(Model& m) const {
  std::swap(m.previous_deformation_gradient, m.deformation_gradient);
  compute_deformation_gradient(m);
  compute_bond_deformation_gradients(m, volume_);
}

void BondAssociatedCorrespondence::compute_force(Model& m) const {
  compute_bond_associated_force(m, volume_);
}

void BondAssociatedCorrespondence::compute_point_stress(Model& m) const { compute_family_average_stress(m); }

}  // namespace periporo
