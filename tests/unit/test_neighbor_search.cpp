// Both neighbour searches give exactly the brute-force lists (sorted, symmetric).
#include <catch2/catch.hpp>

#include <random>

#include "periporo/base/registry.hpp"
#include "periporo/interfaces/neighbor_search.hpp"

using namespace periporo;

namespace {
NeighborLists brute_force(const std::vector<double>& X, int D, double cutoff) {
  const Size n = X.size() / static_cast<Size>(D);
  std::vector<std::vector<Index>> lists(n);
  for (Size i = 0; i < n; ++i)
    for (Size j = 0; j < n; ++j) {
      if (i == j) continue;
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += std::pow(X[D * j + d] - X[D * i + d], 2);
      if (r2 <= cutoff * cutoff) lists[i].push_back(static_cast<Index>(j));
    }
  NeighborLists out;
  out.offset.push_back(0);
  for (const auto& l : lists) {
    out.neighbor.insert(out.neighbor.end(), l.begin(), l.end());
    out.offset.push_back(out.neighbor.size());
  }
  return out;
}

std::vector<double> jittered_lattice(int D, int per_side, double dx, double jitter) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> X;
  const int nz = D == 3 ? per_side : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i) {
        const int idx[3] = {i, j, k};
        for (int d = 0; d < D; ++d) X.push_back((idx[d] + 0.5 + u(random)) * dx);
      }
  return X;
}
}  // namespace

TEST_CASE("cell list and kd-tree reproduce the brute-force neighbour lists") {
  const Registry registry = Registry::with_builtins();
  const SourceLocation here{"test", 0, ""};
  for (int D : {2, 3}) {
    for (double jitter : {0.0, 0.3}) {
      const auto X = jittered_lattice(D, D == 2 ? 20 : 9, 0.1, jitter);
      const double cutoff = 0.3015;
      const NeighborLists expected = brute_force(X, D, cutoff);
      for (const char* name : {"cell_list", "kd_tree"}) {
        const auto& entry = registry.neighbor_search.find(name, here);
        const auto search = entry.create(validate_parameters(entry.schema, {}, here, D));
        const NeighborLists found = search->find(X, D, cutoff);
        INFO(name << " D=" << D << " jitter=" << jitter);
        CHECK(found.offset == expected.offset);
        CHECK(found.neighbor == expected.neighbor);
      }
    }
  }
}
