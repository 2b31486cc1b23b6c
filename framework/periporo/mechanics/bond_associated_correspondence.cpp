#include "periporo/mechanics/bond_associated_correspondence.hpp"

#include <utility>

#include "periporo/mechanics/bond_associated_force.hpp"
#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

BondAssociatedCorrespondence::BondAssociatedCorrespondence(const Parameters& p)
    : volume_(p.string("volume") == "points" ? BondVolume::points : BondVolume::bond) {}

ParameterSchema BondAssociatedCorrespondence::schema() {
  ParameterSchema s;
  s.choice("volume", {"bond", "points"},
           "Where a bond's volume change comes from: bond, its own F_b; points, the average of its ends' "
           "F (det Fbar) with only the isochoric part from the bond (selective variant, for nearly "
           "incompressible or non-dilatant plastic flow; docs/theory.md 3.3).")
      .default_value("bond");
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
}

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
