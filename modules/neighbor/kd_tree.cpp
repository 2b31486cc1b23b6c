// Neighbour search with a kd-tree (nanoflann): the second implementation of the
// interface, useful for irregular point sets; gives the same lists as the cell list.
#include <algorithm>
#include <nanoflann.hpp>

#include "periporo/base/parallel.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/interfaces/neighbor_search.hpp"
#include "modules/neighbor/neighbor_lists.hpp"

namespace periporo {
namespace {

struct PointCloud {
  const std::vector<double>& X;
  int D;
  Size kdtree_get_point_count() const { return X.size() / static_cast<Size>(D); }
  double kdtree_get_pt(Size i, Size d) const { return X[static_cast<Size>(D) * i + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

template <int D>
NeighborLists search(const std::vector<double>& X, double cutoff) {
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<double, PointCloud, double, Size>, PointCloud, D, Size>;
  const PointCloud cloud{X, D};
  Tree tree(D, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const Size n = cloud.kdtree_get_point_count();
  std::vector<std::vector<Index>> lists(n);
  // nanoflann compares squared distances; a tiny relative margin makes the test inclusive
  // and the exact check below decides, as in the cell list.
  const double radius2 = cutoff * cutoff * (1 + 1e-12);
  parallel_for_chunks(n, [&](Size begin, Size end) {
    std::vector<std::pair<Size, double>> found;
    nanoflann::SearchParams params;
    params.sorted = false;
    for (Size i = begin; i < end; ++i) {
      found.clear();
      tree.radiusSearch(&X[D * i], radius2, found, params);
      for (const auto& [j, d2] : found) {
        if (j == i) continue;
        double r2 = 0;
        for (int d = 0; d < D; ++d) {
          const double x = X[D * j + d] - X[D * i + d];
          r2 += x * x;
        }
        if (r2 <= cutoff * cutoff) lists[i].push_back(static_cast<Index>(j));
      }
      std::sort(lists[i].begin(), lists[i].end());
    }
  });
  return compress_neighbor_lists(lists);
}

class KdTree final : public NeighborSearch {
 public:
  explicit KdTree(const Parameters&) {}
  static ParameterSchema schema() { return {}; }
  static const char* summary() { return "kd-tree (nanoflann); for irregular point sets."; }
  NeighborLists find(const std::vector<double>& X, int D, double cutoff) const override {
    return D == 2 ? search<2>(X, cutoff) : search<3>(X, cutoff);
  }
};

const BuiltinRegistration registration([](Registry& r) { r.neighbor_search.add<KdTree>("kd_tree"); });

}  // namespace
}  // namespace periporo
