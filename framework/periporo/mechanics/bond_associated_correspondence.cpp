#include "periporo/mechanics/bond_associated_correspondence.hpp"

#include <cstdio>
#include <utility>

#include "periporo/discretization/consistent_bond_weights.hpp"

#include "periporo/mechanics/bond_associated_force.hpp"
#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/mechanics/sub_family_gradient.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

BondAssociatedCorrespondence::BondAssociatedCorrespondence(const Parameters& p)
    : volume_(bond_volume(p.string("volume"))),
      weights_(p.string("weights") == "consistent" ? Weights::consistent : Weights::shares),
      gradient_(p.string("gradient") == "sub_family" ? Gradient::sub_family : Gradient::breitzman_dayal),
      where_(p.where()) {
  if (gradient_ == Gradient::sub_family && volume_ != BondVolume::bond)
    p.fail("volume",
           "\"" + p.string("volume") +
               "\" takes the volume change from the ends' average gradient, which gradient=\"sub_family\" "
               "does not form: use volume=\"bond\" with it (docs/theory.md 3.8)");
  if (gradient_ == Gradient::sub_family && weights_ == Weights::consistent)
    p.fail("weights",
           "\"consistent\" is computed for the Breitzman-Dayal bond gradient's operator; it is not built for "
           "gradient=\"sub_family\" (docs/theory.md 3.8)");
  if (weights_ == Weights::consistent && volume_ != BondVolume::bond)
    p.fail("weights",
           "\"consistent\" needs volume=\"bond\": with the volume from the points the force flows through the "
           "ends' average gradient too, and no positive weights consistent for both were found "
           "(docs/theory.md 3.7)");
}

BondVolume BondAssociatedCorrespondence::bond_volume(const std::string& name) {
  if (name == "points") return BondVolume::points;
  if (name == "yielding") return BondVolume::yielding;
  return BondVolume::bond;
}

ParameterSchema BondAssociatedCorrespondence::schema() {
  ParameterSchema s;
  s.choice("volume", {"bond", "points", "yielding"},
           "Where a bond's volume change comes from: bond, its own F_b; points, the average of its ends' "
           "F (det Fbar) with only the isochoric part from the bond (selective variant, for nearly "
           "incompressible or non-dilatant plastic flow; docs/theory.md 3.3); yielding, from the bond where "
           "its material is elastic and from the ends where it flows, by the material's yielding indicator "
           "(docs/theory.md 3.3a).")
      .default_value("bond");
  s.choice("weights", {"shares", "consistent"},
           "The bonds' integration weights c_b: shares, the ends' shares V_i w_ij / n_i + V_j w_ji / n_j "
           "(linearly consistent inside a regular lattice only); consistent, the positive weights closest to "
           "them for which a uniform stress leaves no force at interior points of any point cloud (computed "
           "once at set-up; for jittered or imported points; docs/theory.md 3.7).")
      .default_value("shares");
  s.choice("gradient", {"breitzman_dayal", "sub_family"},
           "The bond's deformation gradient: breitzman_dayal, the average of the ends' gradients with the bond's "
           "own stretch (docs/theory.md 3.1); sub_family, the least-squares gradient over the pair's common "
           "neighbours (a lens around the bond's midpoint) with the bond's own stretch (after Chen and Spencer "
           "2019; theory 3.8): more accurate, slower, and in 3D six times the memory; no bond failure.")
      .default_value("breitzman_dayal");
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
  make_sub_families(m);
}

void BondAssociatedCorrespondence::make_sub_families(Model& m) const {
  if (gradient_ != Gradient::sub_family) return;
  if (m.bonds_can_break())
    throw InputError(where_,
                     "gradient=\"sub_family\" does not take <bond_failure> or an <event> that removes points: a broken bond would still couple its "
                     "ends through the lenses of the bonds around it. Use gradient=\"breitzman_dayal\" "
                     "(docs/theory.md 3.8)");
  auto& b = m.bond_integration;
  b.sub_families = make_pair_sub_families(b.first, b.second, m.bonds, m.reference_position, m.dimension);
}

void BondAssociatedCorrespondence::make_weights(Model& m) const {
  if (weights_ != Weights::consistent) return;
  auto& b = m.bond_integration;
  const ConsistencyReport r = make_consistent_bond_weights(b, m.bonds, m.reference_position, m.shape_tensor_inverse,
                                                           m.volume, m.dimension, m.horizon, m.decomposition);
  char line[400];
  std::snprintf(line, sizeof line,
                "consistent: %zu interior points, residual %.2g -> %.2g in %d Newton and %zu CG steps, c_b / c0_b "
                "in [%.3g, %.3g]",
                r.interior_points, r.residual_before, r.residual_after, r.newton_steps, r.conjugate_gradient_steps,
                r.smallest_factor, r.largest_factor);
  b.weight_report = line;
}

void BondAssociatedCorrespondence::reference_changed(Model& m) const {
  make_weights(m);
  make_sub_families(m);
}

// (A restored checkpoint may hold a re-referenced X: the lenses are rebuilt from it.)
void BondAssociatedCorrespondence::bonds_changed(Model& m) const {
  compute_bond_weights(m.bond_integration, m.bonds, m.volume);
  make_sub_families(m);
}

bool BondAssociatedCorrespondence::volume_share_varies(const Model& m) const {
  return gradient_ == Gradient::breitzman_dayal && has_volume_shares(m, volume_);
}

void BondAssociatedCorrespondence::compute_kinematics(Model& m) const {
  std::swap(m.previous_deformation_gradient, m.deformation_gradient);
  compute_deformation_gradient(m);  // the outputs' and the coupled fields' point F
  if (gradient_ == Gradient::sub_family) compute_sub_family_deformation_gradients(m);
  else compute_bond_deformation_gradients(m, volume_);
}

void BondAssociatedCorrespondence::compute_force(Model& m) const {
  if (gradient_ == Gradient::sub_family) compute_sub_family_force(m);
  else compute_bond_associated_force(m, volume_);
}

void BondAssociatedCorrespondence::compute_point_stress(Model& m) const { compute_family_average_stress(m); }

}  // namespace periporo
