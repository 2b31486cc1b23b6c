#include "periporo/mechanics/bond_deformation_gradient.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/mechanics/bond_failure.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

template <int D>
BondKinematics<D> bond_kinematics(const Model& m, Size p) {
  const auto& b = m.bond_integration;
  const Index i = b.first[p], j = b.second[p];
  BondKinematics<D> k;
  k.xi = vec_at<D>(m.reference_position.data(), j) - vec_at<D>(m.reference_position.data(), i);
  const Vec<D> Y = vec_at<D>(m.position.data(), j) - vec_at<D>(m.position.data(), i);
  k.average = 0.5 * (m.deformation_gradient[i].template topLeftCorner<D, D>() +
                     m.deformation_gradient[j].template topLeftCorner<D, D>());
  k.bond = k.average + (Y - k.average * k.xi) * k.xi.transpose() / k.xi.squaredNorm();
  return k;
}

double volume_share(const BondIntegration& b, Size p, BondVolume volume) {
  switch (volume) {
    case BondVolume::bond: return 0.0;
    case BondVolume::points: return b.volume_share.empty() ? 1.0 : b.volume_share[p];
    case BondVolume::yielding: return b.volume_share[p];
  }
  return 0.0;
}

template BondKinematics<2> bond_kinematics<2>(const Model&, Size);
template BondKinematics<3> bond_kinematics<3>(const Model&, Size);

namespace {

bool broken(const BondIntegration& b, Size p) {
  for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q)
    if (b.weight[q] != 0.0) return false;
  return true;
}

// With track_share_volume_changes: the change of ln J_q that the change of share alone made
// over the step, the previous ln(Jbar / J_b) at the new share against the old, and the
// new ln(Jbar / J_b) (0 where it is not defined: a share above 0 then stops the run).
void record_share_volume_change(BondIntegration& b, Size p, double share, double previous, double J, double Jbar) {
  b.share_volume_change[p] = (share - previous) * b.volume_mismatch[p];
  b.volume_mismatch[p] = J > 0.0 && Jbar > 0.0 ? std::log(Jbar / J) : 0.0;
}

// previous_share: the shares of the previous step, when the changes are tracked.
template <int D>
void gradients(Model& m, BondVolume volume, const std::vector<double>& previous_share) {
  auto& b = m.bond_integration;
  std::swap(b.previous_deformation_gradient, b.deformation_gradient);
  ++b.kinematics_count;
  const Size pairs = b.pair_count();
  const bool tracked = !b.volume_mismatch.empty();
  std::atomic<Size> first_bad{pairs};
  parallel_for_chunks(pairs, [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      if (broken(b, p)) {
        for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q)
          b.deformation_gradient[q] = b.previous_deformation_gradient[q];
        if (tracked) b.share_volume_change[p] = 0.0;
        continue;
      }
      const BondKinematics<D> k = bond_kinematics<D>(m, p);
      Mat<D> F = k.bond;
      const double J = F.determinant();
      bool bad = !(J > 0.0) || !std::isfinite(J);
      const double share = volume_share(b, p, volume);
      if (tracked) record_share_volume_change(b, p, share, previous_share[p], J, k.average.determinant());
      if (share > 0.0 && !bad) {
        const double Jbar = k.average.determinant();
        bad = !(Jbar > 0.0);
        F *= volume_factor<D>(Jbar / J, share);
      }
      if (bad) record_lowest(first_bad, p);
      store_pair_gradient<D>(b, p, F);
    }
  });
  if (first_bad.load() < pairs) {
    const Size p = first_bad.load();
    report_inverted_bond(m, p, bond_kinematics<D>(m, p).bond.determinant(), "");
  }
}

}  // namespace

void report_inverted_bond(const Model& m, Size p, double J, const char* over) {
  const auto& b = m.bond_integration;
  const int D = m.dimension;
  std::ostringstream msg;
  msg << "during step " << m.step + 1 << " (from t = " << m.time << " s): the bond between points " << b.first[p]
      << " and " << b.second[p] << " (reference midpoint ";
  for (int d = 0; d < D; ++d)
    msg << (d ? ", " : "(")
        << 0.5 * (m.reference_position[D * b.first[p] + d] + m.reference_position[D * b.second[p] + d]);
  msg << ")) has J = det F_b = " << J << over
      << " (must be positive and finite): the body inverted or the run went unstable";
  throw RunError(msg.str());
}

// a_p = 1 (points) or the largest indicator of the pair's integration points (one per
// material; yielding), times the intact share 1 - max(d_i, d_j) of its ends' families
// when bonds can break (theory 3.6b). The ends' volume det Fbar is a fit over their
// families; a family that lost bonds is fitted on one side only, and its det is no longer
// the clay's volume (in the Sainte-Monique slope at dx = 1.5 the damaged points' mean
// stress reached -7.7 and +1.2 MPa against 0.25 MPa of overburden, and the run went
// unstable). Without bond failure every family is whole and the factor is 1.
void update_volume_shares(Model& m, BondVolume volume) {
  auto& b = m.bond_integration;
  std::vector<double> indicator;  // (one allocation per step: small beside the step)
  if (volume == BondVolume::yielding) m.integration_point_yielding(indicator);
  else indicator.assign(b.size(), 1.0);
  std::vector<double> intact;
  if (m.bonds_can_break()) {
    intact.resize(m.point_count());
    parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
      for (Size i = begin; i < end; ++i) intact[i] = 1.0 - damage(m, i);
    });
  }
  b.volume_share.assign(b.pair_count(), 0.0);
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q)
        b.volume_share[p] = std::max(b.volume_share[p], indicator[q]);
      if (!intact.empty()) b.volume_share[p] *= std::min(intact[b.first[p]], intact[b.second[p]]);
    }
  });
}

bool has_volume_shares(const Model& m, BondVolume volume) {
  if (volume == BondVolume::yielding) return true;
  return volume == BondVolume::points && m.bonds_can_break();
}

void track_share_volume_changes(BondIntegration& b) {
  const Size n = b.pair_count();
  if (b.volume_mismatch.size() == n) return;
  b.volume_mismatch.assign(n, 0.0);
  b.share_volume_change.assign(n, 0.0);
  b.volume_share.assign(n, 0.0);
}

void compute_bond_deformation_gradients(Model& m, BondVolume volume) {
  std::vector<double> previous_share;  // (a copy per step, only when tracked)
  if (!m.bond_integration.volume_mismatch.empty()) previous_share = m.bond_integration.volume_share;
  if (has_volume_shares(m, volume)) update_volume_shares(m, volume);
  m.dimension == 2 ? gradients<2>(m, volume, previous_share) : gradients<3>(m, volume, previous_share);
}

}  // namespace periporo
