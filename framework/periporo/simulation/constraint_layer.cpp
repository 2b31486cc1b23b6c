#include "periporo/simulation/constraint_layer.hpp"

#include "periporo/simulation/model.hpp"

namespace periporo {
namespace {

// Layer points bonded to a point with reach[j] set.
std::vector<char> bonded_to(const Model& m, const std::vector<char>& held, const std::vector<char>& reach) {
  std::vector<char> out(m.point_count(), 0);
  for (Size i = 0; i < m.point_count(); ++i) {
    if (!held[i]) continue;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b)
      if (reach[m.bonds.neighbor[b]]) {
        out[i] = 1;
        break;
      }
  }
  return out;
}

}  // namespace

ThinLayer thin_layer_points(const Model& m, const std::vector<char>& held, const std::vector<char>& free) {
  const Size N = m.point_count();
  const auto X = [&](Size i) { return m.point_vector(m.reference_position, static_cast<Index>(i)); };
  // Where the body lies, seen from a layer point: the mean unit vector to the free points
  // of its family minus the mean unit vector to the layer's points in it. A free side of
  // the body that the layer ends at (a side wall, a platen's corner) cuts both sets
  // alike, so its bias cancels. With the bond-associated formulation, for the layer
  // points bonded to these (their families enter the bond gradients), the sum of theirs.
  const std::vector<char> first = bonded_to(m, held, free);
  std::vector<Vec3> body(N, Vec3::Zero());
  for (Size i = 0; i < N; ++i) {
    if (!first[i]) continue;
    Vec3 to_free = Vec3::Zero(), to_layer = Vec3::Zero();
    int n_free = 0, n_layer = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Size j = static_cast<Size>(m.bonds.neighbor[b]);
      const Vec3 e = (X(j) - X(i)).normalized();
      if (free[j]) to_free += e, ++n_free;
      if (held[j]) to_layer += e, ++n_layer;
    }
    body[i] = to_free / n_free - (n_layer > 0 ? Vec3(to_layer / n_layer) : Vec3::Zero());
  }
  std::vector<char> reached = first;
  if (m.on_bonds()) {
    const std::vector<char> second = bonded_to(m, held, first);
    for (Size i = 0; i < N; ++i) {
      if (!second[i] || first[i]) continue;
      reached[i] = 1;
      for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b)
        if (first[m.bonds.neighbor[b]]) body[i] += body[m.bonds.neighbor[b]].normalized();
    }
  }
  // The relative first moment of each family, sum_j w xi / sum_j w |xi|: zero for a
  // complete family on a regular lattice, a few per cent on an irregular one.
  std::vector<Vec3> moment(N, Vec3::Zero());
  for (Size i = 0; i < N; ++i) {
    double scale = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Vec3 xi = X(m.bonds.neighbor[b]) - X(i);
      moment[i] += m.bonds.weight[b] * xi;
      scale += m.bonds.weight[b] * xi.norm();
    }
    if (scale > 0) moment[i] /= scale;
  }
  // A layer point is cut on the far side if its moment exceeds the mean of the points it
  // is reached from by 0.15 towards the body. Near a free side of the body those points
  // share its cut along the side (their mean moment points across it): only the
  // direction to the body perpendicular to that shared cut counts.
  ThinLayer result;
  for (Size i = 0; i < N; ++i) {
    if (!reached[i] || body[i].norm() == 0) continue;
    ++result.reached;
    const std::vector<char>& from = first[i] ? free : first;
    Vec3 reference = Vec3::Zero();
    int count = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b)
      if (from[m.bonds.neighbor[b]]) reference += moment[m.bonds.neighbor[b]], ++count;
    reference /= count;
    const Vec3 towards_body = body[i].normalized();
    if (reference.norm() > 0.1) {
      // The body points reached from here are cut too. Towards the body: the layer is
      // thinner than one horizon. Across it: they lie along a free side of the body and
      // share its cut, so look only along the remaining direction.
      const Vec3 across = reference.normalized();
      if (across.dot(towards_body) > 0.5) {
        result.points.push_back(static_cast<Index>(i));
        continue;
      }
      const Vec3 along = towards_body - towards_body.dot(across) * across;
      if (along.norm() < 1e-6) continue;
      if ((moment[i] - reference).dot(along.normalized()) > 0.15) result.points.push_back(static_cast<Index>(i));
      continue;
    }
    if ((moment[i] - reference).dot(towards_body) > 0.15) result.points.push_back(static_cast<Index>(i));
  }
  return result;
}

}  // namespace periporo
