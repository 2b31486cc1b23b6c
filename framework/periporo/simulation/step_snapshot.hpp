// The state of a model at the start of a step, kept so that a step that fails
// (inverted point, non-finite value, velocity beyond its bound) can be undone and the
// run can stop with its last good state. Copies every array a step writes.
#pragma once

#include <vector>

#include "periporo/simulation/model.hpp"

namespace periporo {

class StepSnapshot {
 public:
  void save(const Model& m);
  void restore(Model& m) const;
  const std::vector<double>& displacement() const { return displacement_; }
  const std::vector<double>& acceleration() const { return acceleration_; }

 private:
  std::vector<double> displacement_, velocity_, acceleration_, force_density_, body_force_, damping_force_;
  std::vector<Mat3> deformation_gradient_, previous_deformation_gradient_, piola_stress_;
  std::vector<std::vector<double>> material_states_;
  std::vector<double> bond_weight_, shape_tensor_inverse_;  // only with bond failure
  std::vector<double> stabilization_modulus_, elastic_stabilization_modulus_;
  std::vector<char> detached_;
  Size broken_bonds_ = 0;
  EnergyLedger energy_;
  double time_ = 0;
  long step_ = 0;
};

// Stops the run (RunError) if a velocity or acceleration is not finite, or a speed
// exceeds `max_speed` (m/s; 0: no bound), naming the step, time, point and quantity.
void check_motion(const Model& m, double max_speed);

}  // namespace periporo
