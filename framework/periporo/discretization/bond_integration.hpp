// The integration points of the bond-associated correspondence formulation
// (docs/theory.md, section 3): the material is evaluated on every undirected bond
// {i, j}, not at the points. A bond whose two ends belong to different materials
// carries two integration points, one per material, each with the ends' share of the
// bond's weight, so that every material only ever sees its own ends.
//
// Energy: W = sum_q c_q psi(F_q), with c_q the sum over the ends e of the pair that
// carry q's material of V_e w_e / n_e (w_e the bond's weight in e's family, n_e = sum of
// e's weights). For an affine motion sum_q c_q = sum_i V_i: W is exactly the continuum
// energy of the body.
#pragma once

#include <string>
#include <vector>

#include "periporo/base/types.hpp"
#include "periporo/discretization/bond_families.hpp"
#include "periporo/discretization/pair_sub_families.hpp"

namespace periporo {

struct BondIntegration {
  // -- per pair (undirected bond {i, j}, i < j) --
  std::vector<Index> first, second;  // i, j
  std::vector<Size> forward;         // CSR entry i -> j in i's family
  std::vector<Size> backward;        // CSR entry j -> i in j's family
  std::vector<Size> ip_offset;       // pairs + 1: the pair's integration points
  // -- per CSR entry (directed bond) --
  std::vector<Size> pair_of;  // the pair of the entry
  std::vector<Size> ip_of;    // the pair's integration point of the entry owner's material
  // -- per integration point --
  std::vector<Size> pair;      // its pair
  std::vector<int> material;   // index into Model::materials
  std::vector<Size> slot;      // its position in the material's state block
  std::vector<double> weight;  // c_q (0 for a broken bond)
  // -- per pair, optional --
  std::vector<double> pair_factor;  // c_q / (the ends' shares): consistent weights (theory 3.7); empty: 1
  std::string weight_report;        // one line for `check` and `run` when pair_factor is set
  PairSubFamilies sub_families;     // the pairs' lenses: gradient="sub_family" only (theory 3.8)
  std::vector<Mat3> deformation_gradient;           // F_q (plane strain: F33 = 1)
  std::vector<Mat3> previous_deformation_gradient;  // F_q at the start of the step
  std::vector<Mat3> piola_stress;                   // P_q
  // a_p in [0, 1]: the share of the pair's volume change taken from its ends (theory 3.6a);
  // volume="yielding", and "points" with bond failure (theory 3.3a, 3.6b), set from the
  // state at the start of each step.
  std::vector<double> volume_share;
  // Where those shares change and a coupled field follows the bonds' volume (the pore
  // fluid, theory 9.1), per pair: ln(det Fbar / det F_b) of the current F_q, and the part
  // of ln J_q's change over the last step that the change of share alone made at fixed
  // motion, (a_p - a_p,previous) times the previous ln(det Fbar / det F_b). Empty unless
  // track_share_volume_changes() sized them; volume_share and volume_mismatch are then
  // part of the state (step snapshot, checkpoint).
  std::vector<double> volume_mismatch;
  std::vector<double> share_volume_change;
  unsigned long kinematics_count = 0;  // times F and previous F were swapped (StepSnapshot)
  // -- per point --
  std::vector<double> family_volume;  // n_i = sum_j w_ij
  // -- scratch per pair, written by the force stage --
  std::vector<double> pair_stress;  // A_p: D*D, what flows into the ends' F
  std::vector<double> pair_force;   // T_p: D, the direct pair force

  Size pair_count() const { return first.size(); }
  Size size() const { return pair.size(); }
};

// Pairs from symmetric families, integration points by the ends' materials, and the
// weights. Throws std::logic_error if a family is not symmetric.
BondIntegration make_bond_integration(const BondFamilies& bonds, const std::vector<int>& material_of,
                                      const std::vector<double>& volume);

// n_i and c_q from the current bond weights (after bonds broke, or a restored checkpoint).
void compute_bond_weights(BondIntegration& b, const BondFamilies& bonds, const std::vector<double>& volume);

}  // namespace periporo
