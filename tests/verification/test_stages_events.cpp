// Stages and events (simulation/stage.hpp). An event that removes the support of a
// block held against gravity lets it fall freely: every point then has v = -g (t - t_e)
// exactly (no stress, no other force). A damped equilibration stage of a geostatic
// column reaches equilibrium, ends at t = 0 and leaves the outputs to the main run; a
// tolerance it cannot meet stops the run naming the stage. A restart after the event
// continues bitwise as the uninterrupted run.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

const double g = 9.81;

std::string held_block(const std::string& event_time, const std::string& outputs = "") {
  const std::string extra =
      "<boundary_conditions>\n"
      "  <boundary type=\"body_force\" region=\"all\" acceleration=\"0 -9.81\"/>\n"
      "  <boundary name=\"support\" type=\"prescribed_displacement\" region=\"all\" component=\"y\" value=\"0\"/>\n"
      "  <boundary name=\"support\" type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>\n"
      "</boundary_conditions>\n"
      "<events><event time=\"" + event_time + "\" remove_boundary=\"support\"/></events>\n" + outputs;
  return testing::block_scene(2, {{"upper", "1 0.5"}, {"time_step", "1e-3"}, {"end_time", "0.1"}}, extra);
}

double largest_velocity_error(const Model& m, double event_time) {
  const double expected = -g * std::max(0.0, m.time - event_time);
  double worst = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    worst = std::max(worst, std::abs(m.velocity[2 * i + 1] - expected));
    worst = std::max(worst, std::abs(m.velocity[2 * i]));
  }
  return worst;
}

}  // namespace

TEST_CASE("an event removes a named group of boundary conditions at its time") {
  testing::Environment env;
  Scene scene = env.build(held_block("0.05"));
  Simulation& sim = *scene.simulation;
  const TemporaryDirectory scratch("periporo_events");
  double before = 0, after = 0;
  sim.run(scratch.path(), [&](const Progress& p) {
    const double error = largest_velocity_error(sim.model, 0.05);
    (p.time < 0.05 ? before : after) = std::max(p.time < 0.05 ? before : after, error);
  });
  INFO("largest velocity error before the event " << before << ", after " << after << " m/s");
  CHECK(sim.model.boundaries.size() == 1);  // the body force is left
  CHECK(before == 0.0);
  CHECK(after < 1e-12 * g);
  CHECK(sim.model.velocity[1] == Approx(-g * 0.05).epsilon(1e-12));
}

TEST_CASE("events: unknown names and times outside the run are refused") {
  testing::Environment env;
  std::string xml = held_block("0.05");
  xml.replace(xml.find("remove_boundary=\"support\""), 25, "remove_boundary=\"suport\"");
  CHECK_THROWS_WITH(env.build(xml), Catch::Contains("no boundary condition is named 'suport'") &&
                                        Catch::Contains("named ones: support"));
  CHECK_THROWS_WITH(env.build(held_block("0.5")), Catch::Contains("after the end of the run"));
  CHECK_THROWS_WITH(env.build(held_block("-1")), Catch::Contains("before the first stage"));
}

TEST_CASE("a restart after an event continues as the uninterrupted run") {
  testing::Environment env;
  // The landslide output too: it continues its files and its kinetic-energy history.
  const std::string xml = held_block("0.02", "<checkpoint at=\"0.06\"/>\n<outputs><output type=\"landslide\" every=\"0.01\" "
                                             "profiles_at=\"0 0.05 0.1\"/></outputs>\n");
  Scene first = env.build(xml);
  const TemporaryDirectory scratch("periporo_events_restart");
  first.simulation->run(scratch.path());
  const auto lines = [](const std::filesystem::path& f) {
    std::ifstream in(f);
    std::vector<std::string> all;
    for (std::string l; std::getline(in, l);) all.push_back(l);
    return all;
  };
  const auto history = lines(scratch.path() / "landslide.csv");
  const auto summary = lines(scratch.path() / "landslide_summary.txt");
  CHECK(history.size() == 12);  // header + t = 0, 0.01, ..., 0.1
  // Resume in the same folder from the checkpoint at 0.06 s, as `periporo run --restart` does.
  Scene second = env.build(xml);
  restore_checkpoint(*second.simulation, scratch.path() / "checkpoint.h5");
  CHECK(second.simulation->model.time == Approx(0.06).margin(1e-12));
  RunControl control;
  control.resume = true;
  second.simulation->run(scratch.path(), {}, control);
  CHECK(second.simulation->model.boundaries.size() == 1);
  CHECK(second.simulation->model.velocity == first.simulation->model.velocity);
  CHECK(second.simulation->model.displacement == first.simulation->model.displacement);
  CHECK(lines(scratch.path() / "landslide.csv") == history);
  const auto resumed_summary = lines(scratch.path() / "landslide_summary.txt");
  REQUIRE(resumed_summary.size() == summary.size());
  for (std::size_t k = 0; k + 1 < summary.size(); ++k) CHECK(resumed_summary[k] == summary[k]);  // not the wall time
}

namespace {
// A plane-strain column 1 m wide, 4 m high, on a fixed base with rollers on the sides,
// K0 = 0.5 initial stress, equilibrated by a damped stage before t = 0.
std::string column_with_stage(const std::string& tolerance) {
  const testing::ColumnSupports column = testing::column_supports();
  const std::string extra =
      "<regions>\n" + column.regions + "</regions>\n"
      "<initial_stress type=\"geostatic\" surface=\"4\" K0=\"0.5\" region=\"all\"/>\n"
      "<stages><stage name=\"settle\" equilibrium_tolerance=\"" + tolerance + "\">\n"
      "  <integrator type=\"explicit_newmark\" end_time=\"2\" damping=\"adaptive\"/>\n"
      "</stage></stages>\n"
      "<boundary_conditions>\n" + column.boundaries + "</boundary_conditions>\n"
      "<outputs><output type=\"region_history\" region=\"base\" every_steps=\"1\"/></outputs>\n";
  return testing::block_scene(2, {{"lower", "0 -0.7"}, {"upper", "1 4"}, {"stabilization", "0.5"},
                                  {"end_time", "0.01"}, {"shear", "1e6"}, {"bulk", "2e6"},
                                  {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
                                  {"material_extra", "cohesion=\"1e6\" a1=\"0\" a2=\"1.7320508\" a3=\"0\""}},
                              extra);
}
}  // namespace

TEST_CASE("a damped stage equilibrates a geostatic column before t = 0") {
  testing::Environment env;
  Scene scene = env.build(column_with_stage("1e-3"));
  Simulation& sim = *scene.simulation;
  const TemporaryDirectory scratch("periporo_stage");
  double first_time = 1;
  sim.run(scratch.path(), [&](const Progress& p) {
    if (p.stage.empty()) first_time = std::min(first_time, p.time);
  });
  REQUIRE(sim.stage_reports.size() == 1);
  const StageReport& r = sim.stage_reports.front();
  INFO("stage steps " << r.steps << ", out of balance " << r.out_of_balance << ", kinetic energy " << r.kinetic_energy);
  CHECK(r.name == "settle");
  CHECK(r.out_of_balance < 1e-3);
  CHECK(r.kinetic_energy < 1e-6);
  CHECK(first_time == Approx(0.01 / std::ceil(0.01 / sim.time_step)).epsilon(1e-9));  // the first main step
  // The outputs begin with the main run at t = 0; the stage wrote its report.
  std::ifstream history(scratch.path() / "base_history.csv");
  std::string header, row;
  std::getline(history, header);
  std::getline(history, row);
  CHECK(row.substr(0, 4) == "0,0,");
  std::ifstream stages(scratch.path() / "stages.csv");
  std::getline(stages, header);
  std::getline(stages, row);
  CHECK(row.substr(0, 7) == "settle,");
}

TEST_CASE("a stage that cannot reach its tolerance stops the run naming it") {
  testing::Environment env;
  Scene scene = env.build(column_with_stage("1e-30"));
  const TemporaryDirectory scratch("periporo_stage_fail");
  CHECK_THROWS_WITH(scene.simulation->run(scratch.path()),
                    Catch::Contains("stage 'settle'") && Catch::Contains("not in equilibrium"));
}

TEST_CASE("a time step that does not divide end_time: the last step is shortened to land on it") {
  testing::Environment env;
  SceneOptions options;
  options.overrides = {"integrator.time_step=7e-4"};  // 0.1 / 7e-4 = 142.9 steps
  Scene scene = env.build(held_block("0"), options);
  Simulation& sim = *scene.simulation;
  const TemporaryDirectory scratch("periporo_last_step");
  sim.run(scratch.path());
  INFO("ended at t = " << sim.model.time << " after " << sim.model.step << " steps");
  CHECK(sim.model.step == 143);
  CHECK(sim.model.time == Approx(0.1).epsilon(1e-14));
  // Free fall from t = 0: v = -g t at the end, not at 143 x 7e-4 = 0.1001.
  CHECK(largest_velocity_error(sim.model, 0.0) < 1e-12 * g);
}
