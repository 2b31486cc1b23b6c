// Re-referencing after equilibration (docs/theory.md 6.4): a K0-stressed Drucker-Prager
// column under gravity is brought to rest, then its deformed configuration becomes the
// reference. The Kirchhoff stress must carry over exactly (tau = P F^T before, P at
// F = 1 after), F becomes the identity, the reported plastic strain starts from zero,
// and the column stays at rest when the run continues from the new reference (up to
// the stabilisation force of the old reference, which is not carried over).
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/re_reference.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

TEST_CASE("re-referencing an equilibrated geostatic column keeps its stress and its rest") {
  testing::Environment env;
  const std::string extra =
      "<regions><region name=\"base\"><box lower=\"-1 -1\" upper=\"2 0.6\"/></region></regions>\n"
      "<initial_stress type=\"geostatic\" surface=\"4\" K0=\"0.5\"/>\n"
      "<boundary_conditions>\n"
      "  <boundary type=\"body_force\" region=\"all\" acceleration=\"0 -9.81\"/>\n"
      "  <boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>\n"
      "  <boundary type=\"prescribed_displacement\" region=\"base\" component=\"y\" value=\"0\"/>\n"
      "</boundary_conditions>\n";
  Scene scene = env.build(testing::block_scene(
      2, {{"plugin", "drucker_prager"}, {"material", "drucker_prager"}, {"upper", "1 4"}, {"spacing", "0.1"},
          {"density", "2000"}, {"bulk", "5e7"}, {"shear", "3e7"},
          {"material_extra", "cohesion=\"5e4\" friction_angle=\"30\" dilation_angle=\"0\" matching=\"outer_cone\""}},
      extra));
  // The scene's integrator has no damping: bring the column to rest with adaptive damping.
  Registry registry = Registry::with_builtins();
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  const auto& entry = registry.integrator.entries().at("explicit_newmark");
  auto damped = entry.create(validate_parameters(entry.schema, {{"end_time", "1"}, {"damping", "adaptive"}}, {}, 2));
  damped->initialize(m);
  for (int s = 0; s < 6000; ++s) damped->step(m, sim.time_step);
  double speed = 0;
  for (double v : m.velocity) speed = std::max(speed, std::abs(v));
  INFO("largest speed after equilibration " << speed << " m/s");
  REQUIRE(speed < 1e-6);

  std::vector<Mat3> kirchhoff(m.point_count());
  for (Size i = 0; i < m.point_count(); ++i) kirchhoff[i] = m.piola_stress[i] * m.deformation_gradient[i].transpose();
  const std::vector<double> deformed = m.position;
  const double moved = re_reference(m);
  INFO("largest displacement moved into the reference: " << moved << " dx");
  CHECK(moved > 0);
  CHECK(moved < 0.1);
  // The new reference, checked through what is computed from it, not what was assigned:
  // the shape tensors equal sum_j w (x_j - x_i) (x) (x_j - x_i) of the deformed positions
  // (the weights kept), and a fresh force evaluation finds F = 1 and, through the
  // material's re-referenced state, the Kirchhoff stress of before.
  double worst_K = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Size j = static_cast<Size>(m.bonds.neighbor[b]);
      const Eigen::Vector2d xi(deformed[2 * j] - deformed[2 * i], deformed[2 * j + 1] - deformed[2 * i + 1]);
      K += m.bonds.weight[b] * xi * xi.transpose();
    }
    const Eigen::Matrix2d Kinv = Eigen::Map<const Eigen::Matrix2d>(&m.shape_tensor_inverse[4 * i]);
    worst_K = std::max(worst_K, (Kinv * K - Eigen::Matrix2d::Identity()).norm());
  }
  CHECK(worst_K < 1e-10);
  m.update_positions();
  m.compute_internal_force(sim.time_step);
  double worst = 0, worst_F = 0, scale = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    worst_F = std::max(worst_F, (m.deformation_gradient[i] - Mat3::Identity()).norm());
    worst = std::max(worst, (m.piola_stress[i] - kirchhoff[i]).norm());
    scale = std::max(scale, kirchhoff[i].norm());
  }
  INFO("|F - 1| " << worst_F << ", stress change " << worst / scale);
  CHECK(worst_F < 1e-12);
  // The stress is recomputed through the material (b^e, its eigen-decomposition, the
  // exponential map): round-off of a few 1e-13 relative, 1.06e-12 in the sanitized
  // build; 1e-10 leaves room for that and still catches any change of the state.
  CHECK(worst / scale < 1e-10);
  std::vector<double> plastic(m.point_count(), 0.0);
  m.material_output(0, 0, plastic);
  for (double e : plastic) CHECK(std::abs(e) < 1e-12);

  // Continue from the new reference, undamped: the column stays at rest. A free fall
  // over the same time would reach g t = 9.81 x 200 dt. What is not carried over is the
  // stabilisation force of the equilibrated state (its non-affine part z becomes zero
  // with the new reference) and the O(strain) change of the bond vectors under kept
  // weights: measured 5.5e-4 of free fall.
  damped->initialize(m);
  for (int s = 0; s < 200; ++s) sim.integrator->step(m, sim.time_step);
  speed = 0;
  for (double v : m.velocity) speed = std::max(speed, std::abs(v));
  INFO("largest speed 200 steps after re-referencing: " << speed << " m/s (free fall " << 9.81 * 200 * sim.time_step << ")");
  CHECK(speed < 2e-3 * 9.81 * 200 * sim.time_step);
}
