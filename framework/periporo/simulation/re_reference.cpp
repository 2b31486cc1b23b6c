#include "periporo/simulation/re_reference.hpp"

#include <algorithm>
#include <cmath>

#include "periporo/distributed/communicator.hpp"
#include "periporo/mechanics/shape_tensor.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

double re_reference(Model& m) {
  // (A ghost's displacement is its owner's since the step's force computation, which
  // the drift precedes; its velocity is not, but is zeroed below.)
  const Size D = static_cast<Size>(m.dimension);
  double largest = 0;
  for (Size k = D * m.decomposition.owned_begin; k < D * m.decomposition.owned_end; ++k)
    largest = std::max(largest, std::abs(m.displacement[k]));
  largest = Communicator::world().max(largest);
  m.update_positions();
  m.reference_position = m.position;
  std::fill(m.displacement.begin(), m.displacement.end(), 0.0);
  std::fill(m.velocity.begin(), m.velocity.end(), 0.0);
  std::fill(m.acceleration.begin(), m.acceleration.end(), 0.0);
  // K^-1 and m_i from the new X, G_i from them as at set-up (a yield-reduced G_i is
  // recomputed from the material state at the next step).
  m.reference_weighted_volume = compute_shape_tensors(m);
  m.formulation->reference_changed(m);  // what the formulation derived from X (consistent weights)
  m.set_stabilization(m.stabilization);
  std::fill(m.deformation_gradient.begin(), m.deformation_gradient.end(), Mat3::Identity());
  std::fill(m.previous_deformation_gradient.begin(), m.previous_deformation_gradient.end(), Mat3::Identity());
  auto& b = m.bond_integration;
  std::fill(b.deformation_gradient.begin(), b.deformation_gradient.end(), Mat3::Identity());
  std::fill(b.previous_deformation_gradient.begin(), b.previous_deformation_gradient.end(), Mat3::Identity());
  std::fill(b.volume_mismatch.begin(), b.volume_mismatch.end(), 0.0);  // Jbar = J_b = 1 in the new reference
  for (auto& mat : m.materials)
    if (mat.state_stride > 0) mat.model->re_reference_state(mat.state.data(), mat.integration_points.size());
  m.prepare_fields();  // the fields' operators on the new bonds (their values are kept)
  // P at F = 1 from the kept states (a stress update with f = 1 changes no state).
  m.update_stress(0.0);
  m.formulation->compute_force(m);
  return largest / m.spacing;
}

}  // namespace periporo
