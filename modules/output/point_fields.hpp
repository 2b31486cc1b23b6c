// Point fields derived from the model for output: names, components, and how to fill
// them. Shared by the writers of this folder.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "periporo/base/parameters.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

struct PointField {
  std::string name;
  int components;  // 1, 3 (vector, padded to 3D) or 9 (tensor, row-major)
  std::string doc;
  std::function<void(const Model&, std::vector<double>&)> fill;  // size n * components
};

// Every field the writers know, including the extra fields of modules.
std::vector<PointField> available_point_fields(const Model& model);
std::vector<std::string> core_point_field_names();

// The field names an output asked for, with `material_fields` replaced by every material
// output field; an unknown name is an input error at the output's `fields` attribute.
std::vector<std::string> resolve_field_names(const Model& model, const std::vector<std::string>& requested,
                                             const Parameters& output_parameters);

}  // namespace periporo
