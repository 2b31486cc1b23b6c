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

// Points whose remaining bonds no longer span every direction cannot have a shape
// tensor: they leave the body (all their bonds break) and move on as free particles.
// Detaching can leave a neighbour short of bonds in turn, hence the loop. Only an owned
// point's family is whole, so its owner decides; its ghosts follow that decision.
// Collective. Recomputes the shape tensors of every point.
void detach_singular_points(Model& m, Broken& broken) {
  const Communicator& comm = Communicator::world();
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
}

}  // namespace

Size break_stretched_bonds(Model& m) {
  if (m.detached.empty()) m.detached.assign(m.point_count(), 0);
  Broken broken = break_by_stretch(m);
  // On several ranks the detaching is collective: every rank takes part when any bond
  // broke anywhere.
  if (!Communicator::world().any(broken.here > 0)) return 0;
  detach_singular_points(m, broken);
  m.broken_bonds += broken.owned;
  return broken.here;
}

Size remove_points(Model& m, const std::vector<Index>& points) {
  if (m.detached.empty()) m.detached.assign(m.point_count(), 0);
  if (m.removed.empty()) m.removed.assign(m.point_count(), 0);
  Broken broken;
  // Every rank holds the region's ghosts too (regions are selected on all held points),
  // so each breaks the same bonds without an exchange.
  for (Index i : points) {
    const Size n = detach(m, static_cast<Size>(i));
    broken.here += n;
    if (m.decomposition.owns(static_cast<Size>(i))) broken.owned += n;
    m.removed[static_cast<Size>(i)] = 1;
    // At rest from now on: without bonds the next force computation gives L = 0, and
    // Model::compute_body_force leaves them without b; the L of the last step is cleared
    // here because the step after the event starts from it. (The neighbours keep the
    // removed bonds' force for that first half step: the removal happens within dt/2.)
    const Size D = static_cast<Size>(m.dimension);
    for (Size d = D * static_cast<Size>(i); d < D * (static_cast<Size>(i) + 1); ++d)
      m.velocity[d] = m.acceleration[d] = m.force_density[d] = 0.0;
  }
  detach_singular_points(m, broken);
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
