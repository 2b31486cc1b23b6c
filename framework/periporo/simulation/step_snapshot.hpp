// The state of a model at the start of a step, kept so that a step that fails
// (inverted point, non-finite value, velocity beyond its bound) can be undone and the
// run can stop with its last good state. Copies every array a step writes at the
// points; the integration points of bonds (many more) are kept without copies: the
// step's stress update overwrites every bond P, so the snapshot takes the model's P
// buffer and gives it a spare one, and the kinematics swaps the current and previous
// bond F, which a restore swaps back (the previous bond F, which the next step replaces
// before reading it, is not kept).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "periporo/simulation/model.hpp"

namespace periporo {

class StepSnapshot {
 public:
  void save(Model& m);
  void restore(Model& m);
  const std::vector<double>& displacement() const { return displacement_; }
  const std::vector<double>& acceleration() const { return acceleration_; }

 private:
  std::vector<double> displacement_, velocity_, acceleration_, force_density_, body_force_, damping_force_;
  std::vector<Mat3> deformation_gradient_, previous_deformation_gradient_, piola_stress_;
  std::vector<std::vector<double>> material_states_;
  std::map<std::string, std::vector<double>> field_states_;  // the `state` extra fields
  std::vector<double> bond_weight_, shape_tensor_inverse_;  // only with bond failure
  std::vector<double> stabilization_modulus_, elastic_stabilization_modulus_;
  std::vector<char> detached_;
  std::vector<Mat3> bond_piola_stress_;  // the model's buffer of the step's start
  unsigned long bond_kinematics_count_ = 0;
  std::vector<double> volume_share_, volume_mismatch_;  // only when the share changes are tracked
  Size broken_bonds_ = 0;
  EnergyLedger energy_;
  double time_ = 0;
  long step_ = 0;
};

// Stops the run (RunError) if a velocity or acceleration is not finite, or a speed
// exceeds `max_speed` (m/s; 0: no bound), naming the step, time, point and quantity.
void check_motion(const Model& m, double max_speed);

}  // namespace periporo
