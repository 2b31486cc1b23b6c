#include "periporo/mechanics/bond_failure.hpp"

#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/mechanics/shape_tensor.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

// Marks bonds stretched beyond the limit as broken (weight 0). Every held bond is judged
// (the positions of all held points are their owners'), so a ghost's bonds break as on
// its owner. Returns how many broke here, and how many of them are owned points' bonds.
struct Broken {
  Size here = 0, owned = 0;
};
Broken break_by_stretch(Model& m) {
  const double limit = m.bond_failure.critical_stretch;
  const int D = m.dimension;
  std::vector<Size> count(m.point_count(), 0);  // each point breaks only its own bond directions
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i)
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
          ++count[i];
        }
      }
  });
  Broken broken;
  for (Size i = 0; i < count.size(); ++i) {
    broken.here += count[i];
    if (m.decomposition.owns(i)) broken.owned += count[i];
  }
  return broken;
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
  Broken broken = break_by_stretch(m);
  const Communicator& comm = Communicator::world();
  // On several ranks the detaching below is collective: every rank takes part when any
  // bond broke anywhere.
  if (!comm.any(broken.here > 0)) return 0;
  // Points whose remaining bonds no longer span every direction cannot have a shape
  // tensor: they leave the body (all their bonds break) and move on as free particles.
  // Detaching can leave a neighbour short of bonds in turn, hence the loop. Only an owned
  // point's family is whole, so its owner decides; its ghosts follow that decision.
  for (;;) {
    std::vector<Size> singular;
    compute_shape_tensors(m, singular);
    Size fresh = 0;
    for (Size i : singular)
      if (!m.detached[i] && m.decomposition.owns(i)) {
        const Size n = detach(m, i);
        broken.here += n;
        broken.owned += n;
        ++fresh;
      }
    if (m.decomposition.distributed()) {
      std::vector<double> flag(m.detached.begin(), m.detached.end());
      m.exchange_ghosts(flag, 1);
      for (Size i = 0; i < flag.size(); ++i)
        if (flag[i] != 0.0 && !m.detached[i]) broken.here += detach(m, i);
    }
    if (comm.sum(static_cast<long long>(fresh)) == 0) break;
  }
  m.broken_bonds += broken.owned;
  return broken.here;
}

double damage(const Model& m, Size i) {
  double family = 0, broken = 0;
  for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
    const double v = m.volume[static_cast<Size>(m.bonds.neighbor[b])];
    family += v;
    if (m.bonds.weight[b] == 0.0) broken += v;
  }
  return family > 0 ? broken / family : 0.0;
}

void mark_detached_points(Model& m) {
  m.detached.assign(m.point_count(), 0);
  const auto detach_flag = [&](Size i) {
    m.detached[i] = 1;
    m.stabilization_modulus[i] = 0;
    m.elastic_stabilization_modulus[i] = 0;
  };
  // Only an owned point's family is whole: the owners judge, their ghosts follow.
  for (Size i = m.decomposition.owned_begin; i < m.decomposition.owned_end; ++i) {
    bool any = false;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) any = any || m.bonds.weight[b] != 0.0;
    if (!any) detach_flag(i);
  }
  if (!m.decomposition.distributed()) return;
  std::vector<double> flag(m.detached.begin(), m.detached.end());
  m.exchange_ghosts(flag, 1);
  for (Size i = 0; i < flag.size(); ++i)
    if (flag[i] != 0.0) detach_flag(i);
}

}  // namespace periporo
