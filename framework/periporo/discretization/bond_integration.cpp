#include "periporo/discretization/bond_integration.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "periporo/base/parallel.hpp"

namespace periporo {

namespace {

// The entry j -> i in j's family (families are sorted by neighbour).
Size reverse_entry(const BondFamilies& bonds, Index i, Index j) {
  const auto begin = bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(bonds.offset[j]);
  const auto end = bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(bonds.offset[j + 1]);
  const auto it = std::lower_bound(begin, end, i);
  if (it == end || *it != i)
    throw std::logic_error("bond families are not symmetric: point " + std::to_string(i) + " has " +
                        std::to_string(j) + " as a neighbour but not the reverse");
  return static_cast<Size>(it - bonds.neighbor.begin());
}

}  // namespace

BondIntegration make_bond_integration(const BondFamilies& bonds, const std::vector<int>& material_of,
                                      const std::vector<double>& volume) {
  BondIntegration b;
  const Size n = bonds.point_count();
  b.pair_of.assign(bonds.bond_count(), 0);
  b.ip_of.assign(bonds.bond_count(), 0);
  b.ip_offset.push_back(0);
  for (Size i = 0; i < n; ++i)
    for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) {
      const Index j = bonds.neighbor[e];
      if (j < i) continue;  // the pair was made from j's side
      const Size back = reverse_entry(bonds, static_cast<Index>(i), j);
      const Size p = b.first.size();
      b.first.push_back(static_cast<Index>(i));
      b.second.push_back(j);
      b.forward.push_back(e);
      b.backward.push_back(back);
      b.pair_of[e] = b.pair_of[back] = p;
      const int mi = material_of[i], mj = material_of[j];
      b.ip_of[e] = b.pair.size();
      b.pair.push_back(p);
      b.material.push_back(mi);
      if (mj != mi) {
        b.pair.push_back(p);
        b.material.push_back(mj);
      }
      b.ip_of[back] = b.pair.size() - 1;
      b.ip_offset.push_back(b.pair.size());
    }
  // Slots: the order of each material's integration points in its state block.
  std::vector<Size> count;
  b.slot.resize(b.pair.size());
  for (Size q = 0; q < b.pair.size(); ++q) {
    const Size k = static_cast<Size>(b.material[q]);
    if (count.size() <= k) count.resize(k + 1, 0);
    b.slot[q] = count[k]++;
  }
  b.deformation_gradient.assign(b.pair.size(), Mat3::Identity());
  b.previous_deformation_gradient.assign(b.pair.size(), Mat3::Identity());
  b.piola_stress.assign(b.pair.size(), Mat3::Zero());
  compute_bond_weights(b, bonds, volume);
  return b;
}

void compute_bond_weights(BondIntegration& b, const BondFamilies& bonds, const std::vector<double>& volume) {
  const Size n = bonds.point_count();
  b.family_volume.assign(n, 0.0);
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double sum = 0;
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) sum += bonds.weight[e];
      b.family_volume[i] = sum;
    }
  });
  b.weight.assign(b.pair.size(), 0.0);
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      const Index i = b.first[p], j = b.second[p];
      const Size e = b.forward[p], back = b.backward[p];
      // Each end's share V_e w_e / n_e goes to the integration point of its material.
      const auto share = [&](Index end_point, Size entry) {
        const double nv = b.family_volume[end_point];
        return nv > 0 ? volume[end_point] * bonds.weight[entry] / nv : 0.0;
      };
      const double factor = b.pair_factor.empty() ? 1.0 : b.pair_factor[p];
      b.weight[b.ip_of[e]] += factor * share(i, e);
      b.weight[b.ip_of[back]] += factor * share(j, back);
    }
  });
}

}  // namespace periporo
