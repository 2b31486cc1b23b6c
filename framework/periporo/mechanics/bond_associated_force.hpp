// The force density of the bond-associated formulation, the exact derivative of
// W = sum_q c_q psi(F_q) (docs/theory.md 3.2). With n = xi/|xi| and P_q = dpsi/dF at F_q:
//   t_p = sum_{q in p} c_q P_q xi / |xi|^2                   the direct pair force
//   A_p = sum_{q in p} c_q P_q (I - n (x) n)                 what flows through Fbar
//   S_i = 1/2 sum_{pairs p of i} A_p,   Q_i = S_i K_i^-1 / V_i
//   L_i = sum_j w_ij (Q_i + Q_j) xi_ij + (sum_{p: i first} t_p - sum_{p: i second} t_p) / V_i
// The first sum has the gather form of the point force with Q in the role of P K^-1;
// both are sums over i's own bonds, so the result is bitwise identical for any number
// of threads. With BondVolume::points the stress conjugate to F_b and the one conjugate
// to Fbar come from the chain rule of F* = (det Fbar / det F_b)^(1/D) F_b.
#pragma once

#include "periporo/mechanics/bond_deformation_gradient.hpp"

namespace periporo {

class Model;

// Writes model.force_density from the integration points' stresses.
void compute_bond_associated_force(Model& m, BondVolume volume);

// The point stress that outputs read: P_i = sum_j w_ij P_ij / n_i, the family average.
void compute_family_average_stress(Model& m);

}  // namespace periporo
