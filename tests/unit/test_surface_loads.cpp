// Surface loads through the scene: a traction layer carries total force t * area; a
// pressure follows the deformed normal (J F^-T N), so a rigidly rotated block feels the
// pressure along the rotated normal; gravity is rho g on every point.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kLoads =
    "<regions><region name=\"right\"><box lower=\"1.9 -1\" upper=\"3 2\"/></region></regions>\n"
    "<boundary_conditions>"
    "<boundary type=\"{load}\" region=\"{region}\" {values}/>"
    "</boundary_conditions>\n";

Model& loaded(Scene& scene, double t) {
  Model& m = scene.simulation->model;
  m.compute_body_force(t);
  return m;
}

std::string scene_with(const std::string& load, const std::string& values,
                       const std::string& region = "right") {
  std::string extra = kLoads;
  extra.replace(extra.find("{load}"), 6, load);
  extra.replace(extra.find("{region}"), 8, region);
  extra.replace(extra.find("{values}"), 8, values);
  return testing::block_scene(2, {}, extra);
}
}  // namespace

TEST_CASE("a traction layer applies the traction times the loaded area") {
  testing::Environment env;
  Scene scene = env.build(scene_with("traction", "traction=\"2e3 -1e3\" time_function=\"ramp\" ramp_time=\"2\""));
  Model& m = loaded(scene, 1.0);  // half way up the ramp
  Vec3 total = Vec3::Zero();
  for (Size i = 0; i < m.point_count(); ++i) total += m.point_vector(m.body_force, static_cast<Index>(i)) * m.volume[i];
  // Face of the 2 x 1 block at x = 2 has area 1 (per unit thickness).
  CHECK(total.x() == Approx(0.5 * 2e3 * 1.0));
  CHECK(total.y() == Approx(0.5 * -1e3 * 1.0));
}

TEST_CASE("a pressure follows the rotated surface") {
  testing::Environment env;
  Scene scene = env.build(scene_with("pressure", "pressure=\"1e4\" normal=\"1 0\""));
  Model& m = scene.simulation->model;
  const double theta = 0.6;
  const Mat3 R = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  for (auto& F : m.deformation_gradient) F = R;
  loaded(scene, 0.0);
  Vec3 total = Vec3::Zero();
  for (Size i = 0; i < m.point_count(); ++i) total += m.point_vector(m.body_force, static_cast<Index>(i)) * m.volume[i];
  const Vec3 expected = -1e4 * 1.0 * (R * Vec3::UnitX());  // -p n a, area 1
  CHECK((total - expected).norm() < 1e-9 * 1e4);
}

TEST_CASE("gravity is rho g on every point of the region") {
  testing::Environment env;
  Scene scene = env.build(scene_with("body_force", "acceleration=\"0 -9.81\"", "all"));
  Model& m = loaded(scene, 0.0);
  for (Size i = 0; i < m.point_count(); ++i) {
    CHECK(m.body_force[2 * i] == 0.0);
    CHECK(m.body_force[2 * i + 1] == Approx(-9.81 * 1000));
  }
}
