// Gather-form kernels write only their own points: results are bitwise identical for
// one and two threads, and between two runs.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <filesystem>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kLoading =
    "<regions><region name=\"top\"><box lower=\"-1 0.7\" upper=\"3 2\"/></region>"
    "<region name=\"bottom\"><box lower=\"-1 -1\" upper=\"3 0.3\"/></region></regions>\n"
    "<boundary_conditions>"
    "<boundary type=\"prescribed_velocity\" region=\"top\" component=\"y\" value=\"-0.5\"/>"
    "<boundary type=\"prescribed_displacement\" region=\"bottom\" component=\"y\" value=\"0\"/>"
    "<boundary type=\"prescribed_displacement\" region=\"bottom\" component=\"x\" value=\"0\"/>"
    "<boundary type=\"body_force\" region=\"all\" acceleration=\"0.3 -9.81\"/>"
    "</boundary_conditions>\n";

std::vector<double> run(int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(
      2, {{"spacing", "0.02"}, {"stabilization", "0.5"}, {"jitter", "0.1"}, {"end_time", "0.02"}},
      kLoading));
  const TemporaryDirectory dir("periporo_determinism");
  scene.simulation->run(dir.path());
  REQUIRE(scene.simulation->total_steps() > 20);
  std::vector<double> state = scene.simulation->model.displacement;
  state.insert(state.end(), scene.simulation->model.velocity.begin(), scene.simulation->model.velocity.end());
  return state;
}
}  // namespace

TEST_CASE("one and two threads give bitwise identical results, and so do repeated runs") {
  const auto one = run(1);
  const auto two = run(2);
  const auto again = run(2);
  REQUIRE(one.size() == two.size());
  double moved = 0;
  for (double u : one) moved = std::max(moved, std::abs(u));
  CHECK(moved > 1e-4);
  CHECK(one == two);  // exact equality, not a tolerance
  CHECK(two == again);
}
