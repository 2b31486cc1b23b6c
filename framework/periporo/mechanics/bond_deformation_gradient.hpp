// The deformation gradient of a bond {i, j} (Breitzman and Dayal 2018; the Lagrangian
// bond-associated form of Behzadinasab and Foster; docs/theory.md 3.1):
//   F_b = Fbar + (Y - Fbar xi) (x) xi / |xi|^2,   Fbar = (F_i + F_j) / 2,
// the average of the ends' gradients with its component along the bond replaced by the
// bond's own stretch: F_b xi = Y exactly. Symmetric in i and j, so one F per pair.
//
// With BondVolume::points (the selective variant of Scabbia et al. 2025, docs/theory.md
// 3.3) the volume change comes from the ends' gradients and only the isochoric part
// from the bond: F*_b = (det Fbar / det F_b)^(1/D) F_b (in-plane determinants in 2D).
// With BondVolume::yielding only the share a_p of it, where the bond's material flows
// (the bond correction's volume change locks only plastic, isochoric flow; 3.3):
// F*_b = (det Fbar / det F_b)^(a_p/D) F_b, a_p = BondIntegration::volume_share.
// With bond failure both take the ends' volume only as far as their families are intact:
// a_p carries the factor 1 - max(d_i, d_j), d the damage (theory 3.3a).
#pragma once

#include <cmath>

#include "periporo/base/types.hpp"
#include "periporo/discretization/bond_integration.hpp"

namespace periporo {

class Model;

enum class BondVolume { bond, points, yielding };

// phi = (det Fbar / det F_b)^(a/D), the factor that gives F_b the share a of its ends'
// volume change: F*_b = phi F_b. Where the clay flows a = 1, and a square or cube root
// replaces the power (a ninth of a slide's step was spent in pow).
template <int D>
double volume_factor(double ratio, double share) {
  if (share == 1.0) return D == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
  return std::pow(ratio, share / D);
}

// Fbar and F_b of pair p from the point gradients and positions (in-plane block).
template <int D>
struct BondKinematics {
  Mat<D> average;  // Fbar
  Mat<D> bond;     // F_b
  Vec<D> xi;       // reference bond vector X_j - X_i
};
template <int D>
BondKinematics<D> bond_kinematics(const Model& m, Size pair);

// a_p: 0 for BondVolume::bond, 1 for points (volume_share[p] with bond failure),
// volume_share[p] for yielding.
double volume_share(const BondIntegration& b, Size pair, BondVolume volume);

// Whether the pairs carry shares a_p that change in a run: volume="yielding", and
// "points" once bonds can break (theory 3.6b).
bool has_volume_shares(const Model& m, BondVolume volume);

// Asks the pairs to keep BondIntegration::volume_mismatch and share_volume_change, so that a
// coupled field can take the bonds' volume change at the share of the step (theory 9.1).
// Sizes them (and volume_share) to the pairs, zero, unless already sized.
void track_share_volume_changes(BondIntegration& b);

// Writes the integration points' F (3x3, F33 = 1 in plane strain) from the point F
// (already computed) and the positions. A bond with det F_b <= 0 stops the run
// (RunError naming its two points). Broken bonds keep their last F.
void compute_bond_deformation_gradients(Model& m, BondVolume volume);

// F of pair p (in-plane block; F33 = 1 in plane strain) for each of its integration points.
template <int D>
void store_pair_gradient(BondIntegration& b, Size p, const Mat<D>& F) {
  Mat3 F3 = Mat3::Identity();
  F3.template topLeftCorner<D, D>() = F;
  for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q) b.deformation_gradient[q] = F3;
}

// The RunError of a pair whose F_b has J <= 0 or is not finite: step, time, the two
// points and the reference midpoint; `over` qualifies J (e.g. " over its sub-family").
[[noreturn]] void report_inverted_bond(const Model& m, Size pair, double J, const char* over);

}  // namespace periporo
