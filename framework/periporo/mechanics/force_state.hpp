// Correspondence force density in gather form (docs/theory.md 2.1 and 2.2; docs/design.md, Data layout).
//
// The force state of point i on bond xi_ij is T_i = w_ij (Q_i xi_ij + G_i z_ij) with
// Q_i = P_i K_i^-1 and the non-affine part z_ij = Y_ij - F_i xi_ij. Because
// xi_ji = -xi_ij and the weights are symmetric, the force density
//   L_i = sum_j (T_i<xi_ij> - T_j<xi_ji>)
//       = sum_j w_ij [ (B_i + B_j) xi_ij + (G_i + G_j) Y_ij ],   B = Q - G F,
// is a sum over i's own bonds: each point writes only its own force, no atomics,
// and the result is bitwise identical for any number of threads.
#pragma once

namespace periporo {

class Model;

// Builds B_i = P_i K_i^-1 - G_i F_i for every point (in-plane block in 2D).
void compute_bond_operator(Model& model);

// Writes model.force_density from model.position and model.bond_operator.
void compute_force_density(Model& model);

}  // namespace periporo
