#include "periporo/geometry/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace periporo {

namespace {
// Index range of cell centres origin + (k + 1/2) dx inside [lower, upper].
void cell_range(double lower, double upper, double origin, double dx, long& first, long& last) {
  first = static_cast<long>(std::ceil((lower - origin) / dx - 0.5 - 1e-9));
  last = static_cast<long>(std::floor((upper - origin) / dx - 0.5 + 1e-9));
}
// Interleaves the bits of the cell indices (Morton / Z order): points close in space get
// close indices at every scale, so a chunk of points and their neighbours share cache.
std::uint64_t morton_key(const long idx[3], const long first[3]) {
  std::uint64_t key = 0;
  for (int bit = 0; bit < 21; ++bit)
    for (int d = 0; d < 3; ++d)
      key |= ((static_cast<std::uint64_t>(idx[d] - first[d]) >> bit) & 1u) << (3 * bit + d);
  return key;
}

void sort_in_morton_order(LatticePoints& points, std::vector<std::uint64_t>& keys, int D) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  LatticePoints sorted;
  sorted.position.reserve(points.position.size());
  sorted.body.reserve(points.body.size());
  for (std::size_t k : order) {
    for (int d = 0; d < D; ++d) sorted.position.push_back(points.position[D * k + d]);
    sorted.body.push_back(points.body[k]);
  }
  points = std::move(sorted);
}

}  // namespace

LatticePoints generate_lattice(const LatticeSpec& spec, const std::vector<const Shape*>& bodies) {
  if (spec.spacing <= 0) throw std::invalid_argument("lattice spacing must be positive");
  Bounds all;
  for (const Shape* s : bodies) all.include(s->bounds());
  LatticePoints out;
  if (all.empty()) return out;

  const int D = spec.dimension;
  long first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
  for (int d = 0; d < D; ++d)
    cell_range(all.lower[d], all.upper[d], spec.origin[d], spec.spacing, first[d], last[d]);

  std::vector<std::uint64_t> keys;
  std::mt19937_64 random(spec.seed);
  std::uniform_real_distribution<double> offset(-spec.jitter, spec.jitter);
  // x fastest, then y, then z: neighbouring indices are neighbouring in space.
  for (long k = first[2]; k <= last[2]; ++k) {
    for (long j = first[1]; j <= last[1]; ++j) {
      for (long i = first[0]; i <= last[0]; ++i) {
        const long idx[3] = {i, j, k};
        Vec3 p = Vec3::Zero();
        for (int d = 0; d < D; ++d)
          p[d] = spec.origin[d] + (static_cast<double>(idx[d]) + 0.5) * spec.spacing;
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          if (!bodies[b]->contains(p)) continue;
          for (int d = 0; d < D; ++d) {
            const double shift = spec.jitter > 0 ? offset(random) * spec.spacing : 0.0;
            out.position.push_back(p[d] + shift);
          }
          out.body.push_back(static_cast<int>(b));
          keys.push_back(morton_key(idx, first));
          break;
        }
      }
    }
  }
  sort_in_morton_order(out, keys, D);
  return out;
}

}  // namespace periporo
