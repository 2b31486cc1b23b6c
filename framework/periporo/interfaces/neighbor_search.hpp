// Neighbor search: finds, for every point, the points within a cutoff distance in the
// reference configuration (total Lagrangian: done once).
#pragma once

#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

// Compressed-row neighbor lists: the neighbors of point i are
// neighbor[offset[i]] .. neighbor[offset[i+1]-1], in increasing index order, without i.
struct NeighborLists {
  std::vector<Size> offset;
  std::vector<Index> neighbor;
};

class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;
  // positions: n points, `dimension` coordinates each, contiguous.
  // Every pair with |X_j - X_i| <= cutoff is listed (both ways).
  virtual NeighborLists find(const std::vector<double>& positions, int dimension,
                             double cutoff) const = 0;
};

}  // namespace periporo
