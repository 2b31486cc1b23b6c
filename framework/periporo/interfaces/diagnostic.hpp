// A diagnostic computes extra point fields from the evolving model (for instance the
// second-order work). It is created only when an output asks for one of its fields, so
// a scene that does not ask pays nothing.
#pragma once

#include <vector>

#include "periporo/interfaces/constitutive_model.hpp"

namespace periporo {

class Model;

class Diagnostic {
 public:
  virtual ~Diagnostic() = default;
  // The scalar point fields it provides (they become Model::extra_fields).
  virtual std::vector<StateVariable> fields() const = 0;
  // Allocates its fields in the model.
  virtual void bind(Model& model) = 0;
  // Called before every step: remember what the fields need from the current state.
  virtual void before_step(const Model& model) = 0;
  // Fills its fields for the current state (called only before an output writes).
  virtual void update(Model& model) = 0;
};

}  // namespace periporo
