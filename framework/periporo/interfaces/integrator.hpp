// Time integrator: advances the model by one step.
#pragma once

namespace periporo {

class Model;

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Called once before the first step: computes the initial accelerations.
  virtual void initialize(Model& model) = 0;
  // Advances model.time by dt (and model.step by one). If the step fails with a
  // RunError, the model is left in its state at the start of the step.
  virtual void step(Model& model, double dt) = 0;
};

}  // namespace periporo
