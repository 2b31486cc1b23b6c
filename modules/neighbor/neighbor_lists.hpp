// Helper shared by the neighbour searches of this folder.
#pragma once

#include <vector>

#include "periporo/interfaces/neighbor_search.hpp"

namespace periporo {

inline NeighborLists compress_neighbor_lists(const std::vector<std::vector<Index>>& lists) {
  NeighborLists out;
  out.offset.assign(lists.size() + 1, 0);
  for (Size i = 0; i < lists.size(); ++i) out.offset[i + 1] = out.offset[i] + lists[i].size();
  out.neighbor.reserve(out.offset.back());
  for (const auto& l : lists) out.neighbor.insert(out.neighbor.end(), l.begin(), l.end());
  return out;
}

}  // namespace periporo
