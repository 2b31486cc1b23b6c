// Where the entries of the model's arrays lie in a checkpoint (docs/parallel.md,
// "Checkpoints"). A checkpoint holds every array in the order of a one-rank run, whatever
// the number of ranks that wrote it, so that any number of ranks can restore it:
//  - writing, each rank sends the entries it owns; they are a contiguous range of its
//    local entries and of the one-rank order (rank r's follow rank r - 1's), because
//    points are owned in ranges of global ids and every other entry belongs to a point:
//    a bond to the point whose family holds it, a pair {i, j} (i < j) and its
//    integration points to i, a material's state slot to its point or integration point;
//  - restoring, each rank finds the one-rank index of every entry it holds, ghosts
//    included, from the whole body's bond families and point materials, which the
//    checkpoint stores for that purpose.
#pragma once

#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// What one entry of an array belongs to.
enum class Entity { point, bond, pair, integration_point, material_slot };

struct EntityRange {
  Size begin = 0, end = 0;
  Size size() const { return end - begin; }
};

// The local entries of that kind (material: which material's state slots).
Size local_count(const Model& m, Entity e, Size material = 0);
// The owned ones: a contiguous range of local indices.
EntityRange owned_entries(const Model& m, Entity e, Size material = 0);

// The whole body's bonds and materials in the one-rank order: what a restore needs to
// place the local entries (stored as doubles, like every dataset).
struct GlobalTopology {
  std::vector<double> family_size;     // per point
  std::vector<double> bond_neighbor;   // per directed bond: the neighbour's global id
  std::vector<double> point_material;  // per point
};
// This rank's owned part of it (rank order concatenates to the whole).
GlobalTopology owned_topology(const Model& m);

// The one-rank index of every local entry, and the one-rank counts.
struct GlobalIndex {
  std::vector<Size> point, bond, pair, integration_point;
  std::vector<std::vector<Size>> material_slot;  // per material
  Size points = 0, bonds = 0, pairs = 0, integration_points = 0;
  std::vector<Size> material_slots;  // per material
  const std::vector<Size>& of(Entity e, Size material = 0) const;
  Size global_count(Entity e, Size material = 0) const;
};
// Throws InputError (naming `source`) if the local points, bonds or materials are not
// those of the topology: a checkpoint of another body.
GlobalIndex global_index(const Model& m, const GlobalTopology& whole, const std::string& source);

}  // namespace periporo
