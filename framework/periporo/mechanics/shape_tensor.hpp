// Shape tensor K_i = sum_j w_ij xi_ij (x) xi_ij (docs/theory.md 1.2) and its inverse.
#pragma once

#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// Fills model.shape_tensor_inverse. Returns the weighted volumes m_i = tr K_i.
// A point whose shape tensor is singular (too few or collinear bonds) is an input error
// naming the point.
std::vector<double> compute_shape_tensors(Model& model);
// The same, but singular points are returned (increasing) instead of refused; their
// K^-1 is set to zero. Used after bond failure.
std::vector<double> compute_shape_tensors(Model& model, std::vector<Size>& singular);

}  // namespace periporo
