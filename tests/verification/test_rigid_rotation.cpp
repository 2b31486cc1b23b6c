// Rigid rotation (docs/theory.md 8.3): rotating the whole body by 90 degrees, in 10 or in
// 1000 steps, leaves the Hencky stress at round-off relative to the modulus.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <numbers>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
double max_stress_during_rotation(Model& m, int steps) {
  const double K = m.materials.front().moduli.bulk;
  double worst = 0;
  for (int n = 1; n <= steps; ++n) {
    const double theta = 0.5 * std::numbers::pi * n / steps;
    const Mat3 R = Eigen::AngleAxisd(theta, Vec3(0, 0, 1)).toRotationMatrix() *
                   (m.dimension == 3 ? Eigen::AngleAxisd(0.5 * theta, Vec3(1, 0, 0)).toRotationMatrix()
                                     : Mat3::Identity());
    for (Size i = 0; i < m.point_count(); ++i) {
      const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
      const Vec3 x = R * X;
      for (int d = 0; d < m.dimension; ++d) m.displacement[m.dimension * i + d] = x[d] - X[d];
    }
    m.update_positions();
    m.compute_internal_force(1e-3);
    for (Size i = 0; i < m.point_count(); ++i) {
      const Mat3& F = m.deformation_gradient[i];
      const Mat3 cauchy = m.piola_stress[i] * F.transpose() / F.determinant();
      worst = std::max(worst, cauchy.norm() / K);
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("rigid rotation by 90 degrees leaves the Hencky stress at round-off") {
  for (int D : {2, 3}) {
    for (int steps : {10, 1000}) {
      testing::Environment env;
      Scene scene = env.build(testing::block_scene(
          D, {{"upper", D == 2 ? "1 0.5" : "0.5 0.4 0.3"}, {"stabilization", "0.5"}}));
      INFO("D=" << D << " steps=" << steps);
      CHECK(max_stress_during_rotation(scene.simulation->model, steps) < 1e-12);
    }
  }
}
