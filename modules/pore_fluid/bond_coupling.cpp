#include "modules/pore_fluid/bond_coupling.hpp"

#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo::pore_fluid {

namespace {

// s_e: the share of end e (reached through its CSR entry) in the pair's integration
// weight, as compute_bond_weights() forms it. Without pair factors: the pore fluid
// refuses the consistent weights (pore_fluid.cpp, docs/theory.md 9.1).
double end_share(const Model& m, Index end_point, Size entry) {
  const double n = m.bond_integration.family_volume[end_point];
  return n > 0 ? m.volume[end_point] * m.bonds.weight[entry] / n : 0.0;
}

// S_i = sum of point i's shares over its bonds.
void share_sums(const Model& m, std::vector<double>& sum) {
  sum.resize(m.point_count());
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double s = 0;
      for (Size k = m.bonds.offset[i]; k < m.bonds.offset[i + 1]; ++k) s += end_share(m, static_cast<Index>(i), k);
      sum[i] = s;
    }
  });
}

}  // namespace

void fluid_volume_change(const Model& m, std::vector<double>& ln_j_change, std::vector<double>& scratch) {
  const Size n = m.point_count();
  ln_j_change.resize(n);
  if (!m.on_bonds()) {
    parallel_for_chunks(n, [&](Size begin, Size end) {
      for (Size i = begin; i < end; ++i)
        ln_j_change[i] = std::log(m.deformation_gradient[i].determinant() / m.previous_deformation_gradient[i].determinant());
    });
    return;
  }
  const auto& b = m.bond_integration;
  // ln(J_b / J_b,previous) once per pair (its integration points share the bond's F), at
  // the step's share: less the part that a change of share alone made (theory 9.1).
  scratch.resize(b.pair_count());
  const bool tracked = !b.share_volume_change.empty();
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      const Size q = b.ip_offset[p];
      scratch[p] = std::log(b.deformation_gradient[q].determinant() / b.previous_deformation_gradient[q].determinant());
      if (tracked) scratch[p] -= b.share_volume_change[p];
    }
  });
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double weighted = 0, total = 0;
      for (Size k = m.bonds.offset[i]; k < m.bonds.offset[i + 1]; ++k) {
        const double s = end_share(m, static_cast<Index>(i), k);
        weighted += s * scratch[b.pair_of[k]];
        total += s;
      }
      ln_j_change[i] = total > 0 ? weighted / total : 0.0;  // a point with no intact bond: no volume change seen
    }
  });
}

void fluid_volume_ratio(const Model& m, std::vector<double>& J) {
  const Size n = m.point_count();
  J.resize(n);
  if (!m.on_bonds()) {
    parallel_for_chunks(n, [&](Size begin, Size end) {
      for (Size i = begin; i < end; ++i) J[i] = m.deformation_gradient[i].determinant();
    });
    return;
  }
  const auto& b = m.bond_integration;
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double weighted = 0, total = 0;
      for (Size k = m.bonds.offset[i]; k < m.bonds.offset[i + 1]; ++k) {
        const double s = end_share(m, static_cast<Index>(i), k);
        weighted += s * std::log(b.deformation_gradient[b.ip_of[k]].determinant());
        total += s;
      }
      J[i] = total > 0 ? std::exp(weighted / total) : 1.0;
    }
  });
}

void bond_pressures(const Model& m, const std::vector<double>& p, std::vector<double>& pressure,
                    std::vector<double>& share_sum) {
  const auto& b = m.bond_integration;
  share_sums(m, share_sum);
  pressure.assign(b.size(), 0.0);
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size pair = begin; pair < end; ++pair) {
      const Index ends[2] = {b.first[pair], b.second[pair]};
      const Size entries[2] = {b.forward[pair], b.backward[pair]};
      for (int e = 0; e < 2; ++e) {
        const Size q = b.ip_of[entries[e]];  // the integration point that carries this end
        if (!(b.weight[q] > 0) || !(share_sum[ends[e]] > 0)) continue;
        pressure[q] += m.volume[ends[e]] / share_sum[ends[e]] * end_share(m, ends[e], entries[e]) * p[ends[e]] / b.weight[q];
      }
    }
  });
}

}  // namespace periporo::pore_fluid
