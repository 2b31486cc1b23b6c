// Fields given as expressions of position (and time) in the scene: a prescribed
// displacement field, an initial velocity field and an initial stress field
// (docs/theory.md 6.1, 6.4). Each is compared with the closed form that the expression
// writes, through a full run.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/base/error.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/simulation.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
constexpr double kOmega = 0.8;  // rad/s

// A rigid rotation about the origin by kOmega t, as a displacement field.
const std::string kRotation =
    "<boundary_conditions><boundary type=\"prescribed_displacement_field\" region=\"all\" "
    "ux=\"x * (cos(0.8 * t) - 1) - y * sin(0.8 * t)\" uy=\"x * sin(0.8 * t) + y * (cos(0.8 * t) - 1)\"/>"
    "</boundary_conditions>\n";

// The fixture's block with `extra`, run to its end time.
Scene run_block(testing::Environment& env, const std::string& end_time, const std::string& extra) {
  Scene scene = env.build(testing::block_scene(2, {{"end_time", end_time}, {"stabilization", "0.5"}}, extra));
  const TemporaryDirectory scratch("periporo_fields");
  scene.simulation->run(scratch.path());
  return scene;
}

// The message of the input error that the block with `extra` gives, or "accepted".
std::string refusal(const std::string& extra) {
  testing::Environment env;
  try {
    env.build(testing::block_scene(2, {}, extra));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("a prescribed displacement field moves every point as written, with its exact velocity and acceleration") {
  testing::Environment env;
  Scene scene = run_block(env, "1.3", kRotation);
  Model& m = scene.simulation->model;
  REQUIRE(m.time == Approx(1.3).epsilon(1e-14));
  const double c = std::cos(kOmega * m.time), s = std::sin(kOmega * m.time);
  double worst_u = 0, worst_v = 0, worst_a = 0, worst_stress = 0;
  Vec3 expected_reaction = Vec3::Zero();
  for (Size i = 0; i < m.point_count(); ++i) {
    const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
    const Vec3 x(c * X.x() - s * X.y(), s * X.x() + c * X.y(), 0);
    const Vec3 v = kOmega * Vec3(-x.y(), x.x(), 0);
    const Vec3 a = -kOmega * kOmega * x;
    worst_u = std::max(worst_u, (m.point_vector(m.displacement, static_cast<Index>(i)) - (x - X)).norm());
    worst_v = std::max(worst_v, (m.point_vector(m.velocity, static_cast<Index>(i)) - v).norm());
    worst_a = std::max(worst_a, (m.point_vector(m.acceleration, static_cast<Index>(i)) - a).norm());
    const Mat3& F = m.deformation_gradient[i];
    worst_stress = std::max(worst_stress, (m.piola_stress[i] * F.transpose()).norm() / m.materials[0].moduli.bulk);
    expected_reaction += m.density[i] * m.volume[i] * a;
  }
  INFO("errors u " << worst_u << " m, v " << worst_v << " m/s, a " << worst_a << " m/s^2, stress/K " << worst_stress);
  // Round-off of cos and sin at |X| ~ 2 m.
  CHECK(worst_u < 1e-14);
  CHECK(worst_v < 1e-14);
  CHECK(worst_a < 1e-14);
  CHECK(worst_stress < 1e-12);  // a rigid rotation: Hencky stress at round-off
  // The supports exert the centripetal force of the whole body, M a of its centroid.
  std::vector<Index> all(m.point_count());
  for (Size i = 0; i < all.size(); ++i) all[i] = static_cast<Index>(i);
  const Vec3 reaction = m.reaction_force(all);
  CHECK((reaction - expected_reaction).norm() < 1e-9 * expected_reaction.norm());
}

TEST_CASE("a displacement field is refused where it cannot be evaluated, naming the component and the point") {
  const auto field = [](const std::string& attributes) {
    return refusal("<boundary_conditions><boundary type=\"prescribed_displacement_field\" region=\"all\" " +
                   attributes + "/></boundary_conditions>\n");
  };
  CHECK_THAT(field("ux=\"sqrt(x - 1) * t\""), Catch::Contains("ux") && Catch::Contains("sqrt is not defined there") &&
                                                   Catch::Contains("point 0"));
  CHECK_THAT(field("uz=\"t\""), Catch::Contains("no z component"));
  CHECK_THAT(field("ux=\"z * t\""), Catch::Contains("unknown name 'z'"));
  CHECK_THAT(field(""), Catch::Contains("needs at least one of ux, uy"));
  // Two motions of one component: the existing conflict check covers the field too.
  CHECK_THAT(field("ux=\"t\"/><boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\""),
             Catch::Contains("prescribes differently"));
}

TEST_CASE("an initial velocity field starts a free block in rigid motion, after the stages") {
  // A translation plus a rigid spin about (1, 0.5): the block moves without strain, so
  // the centroid translates at v0 and the angular momentum about it stays omega I.
  const std::string extra =
      "<initial_velocity region=\"all\" vx=\"0.3 - 0.8 * (y - 0.5)\" vy=\"-0.1 + 0.8 * (x - 1)\"/>\n"
      "<stages><stage name=\"rest\"><integrator type=\"explicit_newmark\" end_time=\"0.05\" damping=\"adaptive\"/>"
      "</stage></stages>\n";
  testing::Environment env;
  Scene scene = run_block(env, "0.5", extra);
  Model& m = scene.simulation->model;
  double mass = 0;
  Vec3 momentum = Vec3::Zero(), centroid = Vec3::Zero();
  for (Size i = 0; i < m.point_count(); ++i) {
    const double mi = m.density[i] * m.volume[i];
    mass += mi;
    momentum += mi * m.point_vector(m.velocity, static_cast<Index>(i));
    centroid += mi * m.point_vector(m.position, static_cast<Index>(i));
  }
  centroid /= mass;
  double spin = 0, inertia = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double mi = m.density[i] * m.volume[i];
    const Vec3 r = m.point_vector(m.position, static_cast<Index>(i)) - centroid;
    const Vec3 v = m.point_vector(m.velocity, static_cast<Index>(i)) - momentum / mass;
    spin += mi * (r.x() * v.y() - r.y() * v.x());
    inertia += mi * r.squaredNorm();
  }
  INFO("momentum/M " << (momentum / mass).transpose() << ", centroid " << centroid.transpose() << ", spin/I "
                     << spin / inertia);
  // Linear momentum is conserved exactly by the internal forces (they sum to zero).
  CHECK((momentum / mass - Vec3(0.3, -0.1, 0)).norm() < 1e-12);
  CHECK((centroid - Vec3(1 + 0.3 * 0.5, 0.5 - 0.1 * 0.5, 0)).norm() < 1e-12);
  // The angular velocity about the centroid: conserved to the time-integration error.
  CHECK(spin / inertia == Approx(0.8).epsilon(1e-4));
}

TEST_CASE("an initial stress field is held exactly at F = 1 by every built-in material") {
  // A linear-in-depth stress, inside the Drucker-Prager cone of kSoil everywhere.
  const std::string field =
      "<initial_stress type=\"field\" xx=\"-40e3 - 20e3 * (1 - y)\" yy=\"-60e3 - 30e3 * (1 - y)\" "
      "zz=\"-40e3 - 20e3 * (1 - y)\" xy=\"2e3 * x\"/>\n";
  for (const char* material : {"hencky_elastic", "linear_elastic", "drucker_prager"}) {
    std::map<std::string, std::string> setting = {{"material", material}};
    if (std::string(material) == "drucker_prager")
      setting.insert({{"plugin", "drucker_prager"},
                      {"material_extra", "cohesion=\"2e5\" friction_angle=\"30\" dilation_angle=\"0\" matching=\"outer_cone\""}});
    testing::Environment env;
    Scene scene = env.build(testing::block_scene(2, setting, field));
    Model& m = scene.simulation->model;
    m.compute_internal_force(0.0);
    double worst = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
      Mat3 sigma = Mat3::Zero();
      sigma(0, 0) = sigma(2, 2) = -40e3 - 20e3 * (1 - X.y());
      sigma(1, 1) = -60e3 - 30e3 * (1 - X.y());
      sigma(0, 1) = sigma(1, 0) = 2e3 * X.x();
      worst = std::max(worst, (m.piola_stress[i] - sigma).norm() / sigma.norm());
    }
    INFO(material << ": worst relative stress error " << worst);
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("initial fields are refused where they overlap, name a missing component or do not belong") {
  CHECK(refusal("<initial_velocity vx=\"y\"/>\n") == "accepted");
  CHECK_THAT(refusal("<initial_velocity vx=\"1\"/>\n<initial_velocity vy=\"1\"/>\n"),
             Catch::Contains("test.xml:11: <initial_velocity>") && Catch::Contains("overlaps the <initial_velocity> at line 10"));
  CHECK_THAT(refusal("<initial_velocity vz=\"1\"/>\n"), Catch::Contains("no z component"));
  CHECK_THAT(refusal("<initial_velocity vx=\"log(x - 1)\"/>\n"),
             Catch::Contains("attribute 'vx'") && Catch::Contains("log is not defined there at (0.05, 0.05)"));
  CHECK_THAT(refusal("<initial_stress type=\"uniform\" stress=\"1 2 3 4\" xy=\"1\"/>\n"),
             Catch::Contains("attribute 'xy': belongs to type=\"field\""));
  CHECK_THAT(refusal("<initial_stress type=\"field\" xz=\"1\"/>\n"), Catch::Contains("no xz component"));
}
