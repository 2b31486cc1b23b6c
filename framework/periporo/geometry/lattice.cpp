#include "periporo/geometry/lattice.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace periporo {

namespace {
// Index range of cell centres origin + (k + 1/2) dx inside [lower, upper].
void cell_range(double lower, double upper, double origin, double dx, long& first, long& last) {
  first = static_cast<long>(std::ceil((lower - origin) / dx - 0.5 - 1e-9));
  last = static_cast<long>(std::floor((upper - origin) / dx - 0.5 + 1e-9));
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
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace periporo
