// Boundary conditions act on the points of one region. A condition either prescribes
// motion (some displacement/velocity components) or contributes a force density, or
// both; each hook loops only over its own points.
#pragma once

#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;
class SetupContext;

class BoundaryCondition {
 public:
  virtual ~BoundaryCondition() = default;

  // Resolves regions and checks the condition against the model (after set-up).
  virtual void bind(const SetupContext& context) = 0;

  // After the drift: overwrite prescribed displacement and velocity components at time t.
  virtual void impose_motion(Model& /*model*/, double /*t*/) const {}
  // Adds this condition's force density (per reference volume) to model.body_force.
  virtual void add_force_density(Model& /*model*/, double /*t*/) const {}
  // After the accelerations are assembled: overwrite prescribed acceleration components.
  virtual void impose_acceleration(Model& /*model*/, double /*t*/) const {}

  virtual bool prescribes_motion() const { return false; }
  virtual bool applies_force() const { return false; }
};

}  // namespace periporo
