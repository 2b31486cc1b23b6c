#include "periporo/checkpoint/global_layout.hpp"

#include <algorithm>

#include "periporo/base/error.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

Size lower(const std::vector<Index>& sorted, Size value) {
  return static_cast<Size>(std::lower_bound(sorted.begin(), sorted.end(), static_cast<Index>(value)) - sorted.begin());
}

EntityRange owned_pairs(const Model& m) {
  const auto& first = m.bond_integration.first;
  return {lower(first, m.decomposition.owned_begin), lower(first, m.decomposition.owned_end)};
}

}  // namespace

Size local_count(const Model& m, Entity e, Size material) {
  switch (e) {
    case Entity::point: return m.point_count();
    case Entity::bond: return m.bonds.bond_count();
    case Entity::pair: return m.bond_integration.pair_count();
    case Entity::integration_point: return m.bond_integration.size();
    case Entity::material_slot: return m.materials[material].integration_points.size();
  }
  return 0;
}

EntityRange owned_entries(const Model& m, Entity e, Size material) {
  const Decomposition& d = m.decomposition;
  switch (e) {
    case Entity::point: return {d.owned_begin, d.owned_end};
    case Entity::bond: return {m.bonds.offset[d.owned_begin], m.bonds.offset[d.owned_end]};
    case Entity::pair: return owned_pairs(m);
    case Entity::integration_point: {
      const EntityRange p = owned_pairs(m);
      return {m.bond_integration.ip_offset[p.begin], m.bond_integration.ip_offset[p.end]};
    }
    case Entity::material_slot: {
      // Slots follow their integration points (points, or bonds' ones), in increasing order.
      const EntityRange ip = m.on_bonds() ? owned_entries(m, Entity::integration_point) : EntityRange{d.owned_begin, d.owned_end};
      const auto& points = m.materials[material].integration_points;
      return {lower(points, ip.begin), lower(points, ip.end)};
    }
  }
  return {};
}

GlobalTopology owned_topology(const Model& m) {
  GlobalTopology t;
  const Decomposition& d = m.decomposition;
  for (Size i = d.owned_begin; i < d.owned_end; ++i) {
    t.family_size.push_back(static_cast<double>(m.bonds.offset[i + 1] - m.bonds.offset[i]));
    for (Size e = m.bonds.offset[i]; e < m.bonds.offset[i + 1]; ++e)
      t.bond_neighbor.push_back(static_cast<double>(m.global_id(m.bonds.neighbor[e])));
    t.point_material.push_back(m.material_of[i]);
  }
  return t;
}

const std::vector<Size>& GlobalIndex::of(Entity e, Size material) const {
  switch (e) {
    case Entity::point: return point;
    case Entity::bond: return bond;
    case Entity::pair: return pair;
    case Entity::integration_point: return integration_point;
    case Entity::material_slot: break;
  }
  return material_slot[material];
}

Size GlobalIndex::global_count(Entity e, Size material) const {
  switch (e) {
    case Entity::point: return points;
    case Entity::bond: return bonds;
    case Entity::pair: return pairs;
    case Entity::integration_point: return integration_points;
    case Entity::material_slot: break;
  }
  return material_slots[material];
}

// One pass over the whole body in the one-rank order, counting points, bonds, pairs,
// integration points and state slots as a one-rank run numbers them
// (discretization/bond_integration.cpp: a pair {g, n} for every neighbour n > g, with an
// integration point for g's material and one more for n's if it differs; slots per
// material in integration-point order), and matching the local points and their families
// (both in increasing global id) as it goes.
GlobalIndex global_index(const Model& m, const GlobalTopology& whole, const std::string& source) {
  const auto mismatch = [&](const std::string& what) {
    return InputError(source + ": the checkpoint's body differs from this scene's (" + what +
                      "): it belongs to another scene");
  };
  const Size N = whole.family_size.size(), K = m.materials.size();
  if (whole.point_material.size() != N) throw mismatch("point materials");
  const bool on_bonds = m.on_bonds();
  const BondIntegration& b = m.bond_integration;
  GlobalIndex x;
  x.point.assign(m.point_count(), 0);
  x.bond.assign(m.bonds.bond_count(), 0);
  x.pair.assign(b.pair_count(), 0);
  x.integration_point.assign(b.size(), 0);
  x.material_slot.resize(K);
  for (Size k = 0; k < K; ++k) x.material_slot[k].assign(m.materials[k].integration_points.size(), 0);
  x.material_slots.assign(K, 0);
  std::vector<Size> local_point_slots(K, 0);
  Size i = 0;  // the next local point
  for (Size g = 0; g < N; ++g) {
    const Size family = static_cast<Size>(whole.family_size[g]);
    if (x.bonds + family > whole.bond_neighbor.size()) throw mismatch("bond neighbours");
    const Size kg = static_cast<Size>(whole.point_material[g]);
    if (kg >= K) throw mismatch("a point's material");
    const bool here = i < m.point_count() && static_cast<Size>(m.global_id(i)) == g;
    if (here) {
      if (static_cast<Size>(m.material_of[i]) != kg) throw mismatch("the material of point " + std::to_string(g));
      x.point[i] = g;
      if (!on_bonds) x.material_slot[kg][local_point_slots[kg]++] = x.material_slots[kg];
    }
    if (!on_bonds) ++x.material_slots[kg];
    Size e = here ? m.bonds.offset[i] : 0;
    const Size e_end = here ? m.bonds.offset[i + 1] : 0;
    for (Size eg = x.bonds; eg < x.bonds + family; ++eg) {
      const Size n = static_cast<Size>(whole.bond_neighbor[eg]);
      if (n >= N) throw mismatch("bond neighbours");
      const bool matched = e < e_end && static_cast<Size>(m.global_id(m.bonds.neighbor[e])) == n;
      if (matched) x.bond[e] = eg;
      if (on_bonds && n > g) {
        const Size kn = static_cast<Size>(whole.point_material[n]);
        const Size count = kn == kg ? 1 : 2;
        if (matched) {
          const Size p = b.pair_of[e];
          x.pair[p] = x.pairs;
          if (b.ip_offset[p + 1] - b.ip_offset[p] != count) throw mismatch("the materials of a bond's ends");
          for (Size t = 0; t < count; ++t) {
            const Size q = b.ip_offset[p] + t, k = t == 0 ? kg : kn;
            if (static_cast<Size>(b.material[q]) != k) throw mismatch("the materials of a bond's ends");
            x.integration_point[q] = x.integration_points + t;
            x.material_slot[k][b.slot[q]] = x.material_slots[k];
          }
        }
        for (Size t = 0; t < count; ++t) ++x.material_slots[t == 0 ? kg : kn];
        x.integration_points += count;
        ++x.pairs;
      }
      if (matched) ++e;
    }
    if (here) {
      if (e != e_end) throw mismatch("the bonds of point " + std::to_string(g));
      ++i;
    }
    x.bonds += family;
  }
  if (i != m.point_count() || x.bonds != whole.bond_neighbor.size()) throw mismatch("the number of points or bonds");
  x.points = N;
  return x;
}

}  // namespace periporo
