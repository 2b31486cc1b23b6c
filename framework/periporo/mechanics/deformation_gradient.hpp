// Nonlocal deformation gradient F_i = (sum_j w_ij Y_ij (x) xi_ij) K_i^-1 (paper eq. 4)
// and its rate Fdot_i = (sum_j w_ij (v_j - v_i) (x) xi_ij) K_i^-1 (paper eq. 10).
#pragma once

#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// Writes model.deformation_gradient from model.position (3x3, F33 = 1 in plane strain).
// A point with det F <= 0 or a non-finite F stops the run (RunError naming the point).
void compute_deformation_gradient(Model& model);

// Fdot for every point from the velocities (used by diagnostics, not by the step).
std::vector<Mat3> compute_deformation_gradient_rate(const Model& model);

}  // namespace periporo
