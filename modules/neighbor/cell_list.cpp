// Neighbour search with a uniform cell list of side = cutoff: each point's neighbours
// lie in its own and the adjacent cells. Linear in the number of points.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "periporo/base/parallel.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/interfaces/neighbor_search.hpp"
#include "modules/neighbor/neighbor_lists.hpp"

namespace periporo {
namespace {

class CellList final : public NeighborSearch {
 public:
  explicit CellList(const Parameters&) {}
  static ParameterSchema schema() { return {}; }
  static const char* summary() { return "Uniform cell list (the default); linear cost."; }

  NeighborLists find(const std::vector<double>& X, int D, double cutoff) const override {
    const Size n = X.size() / static_cast<Size>(D);
    Vec3 lower = Vec3::Constant(1e300);
    for (Size i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) lower[d] = std::min(lower[d], X[D * i + d]);
    auto cell_of = [&](Size i, int d) {
      return static_cast<long>(std::floor((X[D * i + d] - lower[d]) / cutoff));
    };
    // Cells hashed by their integer coordinates; each holds its points in index order.
    auto key = [](long a, long b, long c) {
      return (static_cast<unsigned long>(a) * 73856093UL) ^
             (static_cast<unsigned long>(b) * 19349663UL) ^ (static_cast<unsigned long>(c) * 83492791UL);
    };
    struct Cell { long c[3]; std::vector<Index> points; };
    std::unordered_map<unsigned long, std::vector<Cell>> cells;
    auto find_cell = [&](long a, long b, long c) -> const Cell* {
      auto it = cells.find(key(a, b, c));
      if (it == cells.end()) return nullptr;
      for (const auto& cell : it->second)
        if (cell.c[0] == a && cell.c[1] == b && cell.c[2] == c) return &cell;
      return nullptr;
    };
    for (Size i = 0; i < n; ++i) {
      long c[3] = {0, 0, 0};
      for (int d = 0; d < D; ++d) c[d] = cell_of(i, d);
      auto& bucket = cells[key(c[0], c[1], c[2])];
      auto it = std::find_if(bucket.begin(), bucket.end(), [&](const Cell& cell) {
        return cell.c[0] == c[0] && cell.c[1] == c[1] && cell.c[2] == c[2];
      });
      if (it == bucket.end()) {
        bucket.push_back({{c[0], c[1], c[2]}, {}});
        it = bucket.end() - 1;
      }
      it->points.push_back(static_cast<Index>(i));
    }
    const double cutoff2 = cutoff * cutoff;
    const long reach_z = D == 3 ? 1 : 0;
    std::vector<std::vector<Index>> lists(n);
    parallel_for_chunks(n, [&](Size begin, Size end) {
      for (Size i = begin; i < end; ++i) {
        long c[3] = {0, 0, 0};
        for (int d = 0; d < D; ++d) c[d] = cell_of(i, d);
        for (long dz = -reach_z; dz <= reach_z; ++dz)
          for (long dy = -1; dy <= 1; ++dy)
            for (long dx = -1; dx <= 1; ++dx) {
              const Cell* cell = find_cell(c[0] + dx, c[1] + dy, c[2] + dz);
              if (!cell) continue;
              for (Index j : cell->points) {
                if (j == i) continue;
                double r2 = 0;
                for (int d = 0; d < D; ++d) {
                  const double x = X[D * j + d] - X[D * i + d];
                  r2 += x * x;
                }
                if (r2 <= cutoff2) lists[i].push_back(j);
              }
            }
        std::sort(lists[i].begin(), lists[i].end());
      }
    });
    return compress_neighbor_lists(lists);
  }
};

const BuiltinRegistration registration([](Registry& r) { r.neighbor_search.add<CellList>("cell_list"); });

}  // namespace
}  // namespace periporo
