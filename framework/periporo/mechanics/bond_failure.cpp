#include "periporo/mechanics/bond_failure.hpp"

#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/mechanics/shape_tensor.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

// Marks bonds stretched beyond the limit as broken (weight 0); returns how many.
Size break_by_stretch(Model& m) {
  const double limit = m.bond_failure.critical_stretch;
  const int D = m.dimension;
  // Each point breaks only its own bond directions; the count is summed in a fixed order.
  const double broken = deterministic_sum(m.point_count(), [&](Size i) {
    double count = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      if (m.bonds.weight[b] == 0.0) continue;
      const Size j = static_cast<Size>(m.bonds.neighbor[b]);
      double xi2 = 0, y2 = 0;
      for (int d = 0; d < D; ++d) {
        const double xi = m.reference_position[D * j + d] - m.reference_position[D * i + d];
        const double y = m.position[D * j + d] - m.position[D * i + d];
        xi2 += xi * xi;
        y2 += y * y;
      }
      if (std::sqrt(y2 / xi2) - 1.0 > limit) {
        m.bonds.weight[b] = 0.0;
        count += 1;
      }
    }
    return count;
  });
  return static_cast<Size>(broken);
}

// Breaks every bond of point i in both directions; returns how many directions broke.
Size detach(Model& m, Size i) {
  Size broken = 0;
  for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
    if (m.bonds.weight[b] == 0.0) continue;
    m.bonds.weight[b] = 0.0;
    ++broken;
    const Size j = static_cast<Size>(m.bonds.neighbor[b]);
    for (Size r = m.bonds.offset[j]; r < m.bonds.offset[j + 1]; ++r)
      if (static_cast<Size>(m.bonds.neighbor[r]) == i && m.bonds.weight[r] != 0.0) {
        m.bonds.weight[r] = 0.0;
        ++broken;
      }
  }
  m.detached[i] = 1;
  m.stabilization_modulus[i] = 0;
  m.elastic_stabilization_modulus[i] = 0;
  return broken;
}

}  // namespace

Size break_stretched_bonds(Model& m) {
  if (m.detached.empty()) m.detached.assign(m.point_count(), 0);
  Size broken = break_by_stretch(m);
  if (broken == 0) return 0;
  // Points whose remaining bonds no longer span every direction cannot have a shape
  // tensor: they leave the body (all their bonds break) and move on as free particles.
  // Detaching can leave a neighbour short of bonds in turn, hence the loop.
  for (;;) {
    std::vector<Size> singular;
    compute_shape_tensors(m, singular);
    Size fresh = 0;
    for (Size i : singular)
      if (!m.detached[i]) {
        broken += detach(m, i);
        ++fresh;
      }
    if (fresh == 0) break;
  }
  m.broken_bonds += broken;
  return broken;
}

void mark_detached_points(Model& m) {
  m.detached.assign(m.point_count(), 0);
  for (Size i = 0; i < m.point_count(); ++i) {
    bool any = false;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) any = any || m.bonds.weight[b] != 0.0;
    if (!any) {
      m.detached[i] = 1;
      m.stabilization_modulus[i] = 0;
      m.elastic_stabilization_modulus[i] = 0;
    }
  }
}

}  // namespace periporo
