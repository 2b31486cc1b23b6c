#include "periporo/mechanics/point_correspondence.hpp"

#include <utility>

#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/mechanics/force_state.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

const char* PointCorrespondence::summary() {
  return "One deformation gradient and stress per point (paper eqs. 4-9), zero-energy modes held by the "
         "<stabilization> penalty.";
}

void PointCorrespondence::prepare(Model& m) const {
  m.bond_integration = {};
  for (auto& mat : m.materials) mat.integration_points = mat.points;
}

void PointCorrespondence::compute_kinematics(Model& m) const {
  std::swap(m.previous_deformation_gradient, m.deformation_gradient);
  compute_deformation_gradient(m);
}

void PointCorrespondence::compute_force(Model& m) const {
  compute_bond_operator(m);
  compute_force_density(m);
}

}  // namespace periporo
