// A run that goes unstable stops with its last good state: the model (and so the outputs
// and the checkpoint written from it) must then equal, bit for bit, a run that simply
// ended at that step. On bonds this includes every integration point's F, previous F
// and P, and the point stresses averaged from them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "periporo/interfaces/integrator.hpp"

#include "periporo/base/error.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/simulation.hpp"
#include "periporo/simulation/step_snapshot.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kLoading =
    "<regions><region name=\"bottom\"><box lower=\"-1 -1\" upper=\"3 0.3\"/></region></regions>\n"
    "<boundary_conditions>"
    "<boundary type=\"prescribed_displacement\" region=\"bottom\" component=\"y\" value=\"0\"/>"
    "<boundary type=\"body_force\" region=\"all\" acceleration=\"0.3 -9.81\"/>"
    "</boundary_conditions>\n";

struct Fields {
  std::vector<double> point;  // u, v, material states
  std::vector<Mat3> F, F_previous, P, point_P;
};

Fields fields_of(const Model& m) {
  Fields f;
  f.point = m.displacement;
  f.point.insert(f.point.end(), m.velocity.begin(), m.velocity.end());
  for (const auto& mat : m.materials) f.point.insert(f.point.end(), mat.state.begin(), mat.state.end());
  f.F = m.bond_integration.deformation_gradient;
  f.F_previous = m.bond_integration.previous_deformation_gradient;
  f.P = m.bond_integration.piola_stress;
  f.point_P = m.piola_stress;
  return f;
}

// A bond-associated block with a fixed time step.
std::string exactly(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
Scene scene(testing::Environment& env, double end_time, double dt) {
  return env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"correspondence", "type=\"bond_associated\""}, {"time_step", exactly(dt)},
          {"end_time", exactly(end_time)}},
      kLoading));
}
}  // namespace

TEST_CASE("an unstable bond-associated run keeps exactly the state of its last good step") {
  testing::Environment env;
  Scene probe = env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"correspondence", "type=\"bond_associated\""}, {"end_time", "1"}}, kLoading));
  const double unstable = 3 * probe.simulation->time_step;
  Scene failing = scene(env, 10, unstable);
  const TemporaryDirectory first("periporo_last_good");
  long last_good = -1;
  try {
    failing.simulation->run(first.path());
  } catch (const RunError&) {
    last_good = failing.simulation->model.step;
  }
  REQUIRE(last_good > 0);
  INFO("unstable after step " << last_good);
  // The same scene stepped by hand to the last good step (a run to that end time would
  // shorten its last step by round-off to land on it).
  Scene clean = scene(env, 10, unstable);
  Simulation& sim = *clean.simulation;
  sim.integrator->initialize(sim.model);
  for (long n = 0; n < last_good; ++n) sim.integrator->step(sim.model, unstable);
  const Fields a = fields_of(failing.simulation->model), b = fields_of(clean.simulation->model);
  double worst = 0;
  for (std::size_t q = 0; q < a.F.size(); ++q) worst = std::max(worst, (a.F[q] - b.F[q]).norm());
  double worst_prev = 0;
  for (std::size_t q = 0; q < a.F.size(); ++q) worst_prev = std::max(worst_prev, (a.F_previous[q] - b.F[q]).norm());
  double worst_point = 0;
  std::size_t where = 0;
  for (std::size_t q = 0; q < a.point.size(); ++q)
    if (std::abs(a.point[q] - b.point[q]) > worst_point) worst_point = std::abs(a.point[q] - b.point[q]), where = q;
  INFO("point fields differ by " << worst_point << " at entry " << where << " of " << a.point.size() << " (u, v: "
                                 << 2 * failing.simulation->model.point_count() << " each)");
  INFO("F differs by " << worst << ", previous F of the failed run from the clean F by " << worst_prev);
  CHECK(a.point == b.point);
  CHECK(a.F == b.F);
  CHECK(a.P == b.P);
  CHECK(a.point_P == b.point_P);
}

TEST_CASE("a run stopped by the speed bound after its stress update keeps the material state of its last good step") {
  // An inverted bond stops a step before the stress update; the speed bound stops it
  // after, when every integration point's state has already been written: the snapshot
  // must put the states back. The block settles under gravity on its fixed base, and
  // its points pass max_speed = 0.1 m/s within about 0.01 s (the tenth step).
  testing::Environment env;
  Scene probe = env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"correspondence", "type=\"bond_associated\""}, {"end_time", "1"}}, kLoading));
  const double dt = probe.simulation->time_step;
  auto bounded = [&] {
    return env.build(testing::block_scene(2,
                                          {{"spacing", "0.05"},
                                           {"correspondence", "type=\"bond_associated\""},
                                           {"time_step", exactly(dt)},
                                           {"end_time", "1"},
                                           {"integrator_extra", "max_speed=\"0.1\""}},
                                          kLoading));
  };
  Scene failing = bounded();
  const TemporaryDirectory dir("periporo_last_good_speed");
  long last_good = -1;
  std::string message;
  try {
    failing.simulation->run(dir.path());
  } catch (const RunError& e) {
    last_good = failing.simulation->model.step;
    message = e.what();
  }
  REQUIRE(last_good > 0);
  INFO("stopped after step " << last_good << ": " << message);
  CHECK(message.find("max_speed") != std::string::npos);
  Scene clean = bounded();
  Simulation& sim = *clean.simulation;
  sim.integrator->initialize(sim.model);
  for (long n = 0; n < last_good; ++n) sim.integrator->step(sim.model, dt);
  const Fields a = fields_of(failing.simulation->model), b = fields_of(clean.simulation->model);
  CHECK(a.point == b.point);  // u, v and every material state
  CHECK(a.F == b.F);
  CHECK(a.P == b.P);
}

TEST_CASE("on bonds the point stress that outputs write is the family average of that step") {
  // While it steps the run leaves P_i (an average for outputs alone) until it writes.
  testing::Environment env;
  Scene s = env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"correspondence", "type=\"bond_associated\""}, {"end_time", "0.01"}},
      std::string(kLoading) + "<outputs><output type=\"point_table\" fields=\"stress\" every_steps=\"7\"/></outputs>\n"));
  const TemporaryDirectory dir("periporo_point_stress");
  s.simulation->run(dir.path());
  const Model& m = s.simulation->model;
  REQUIRE(m.step > 7);
  // The last table, written at the final step, against the model's stress after the run.
  std::vector<std::filesystem::path> tables;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "points")) tables.push_back(e.path());
  std::sort(tables.begin(), tables.end());
  REQUIRE(tables.size() >= 2);
  std::ifstream in(tables.back());
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream columns(header);
  for (std::string c; std::getline(columns, c, ',');) names.push_back(c);
  const auto column = std::find(names.begin(), names.end(), "stress_yy") - names.begin();
  REQUIRE(column < static_cast<long>(names.size()));
  double worst = 0, scale = 0;
  for (Size i = 0; std::getline(in, line); ++i) {
    std::stringstream row(line);
    std::string value;
    for (long c = 0; c <= column; ++c) std::getline(row, value, ',');
    const Mat3& F = m.deformation_gradient[i];
    const double expected = (m.piola_stress[i] * F.transpose() / F.determinant())(1, 1);
    worst = std::max(worst, std::abs(std::stod(value) - expected));
    scale = std::max(scale, std::abs(expected));
  }
  INFO("largest difference " << worst << " Pa of stresses up to " << scale << " Pa");
  CHECK(scale > 0);
  CHECK(worst <= 1e-12 * scale);
}

// An integrator that updates the stress twice in one step must still get the step's
// start back from the snapshot, and one that fails before its update must find the
// states as they were. (A variant of the snapshot that kept the states in a spare buffer,
// swapped in by the first update after save(), needed this test; it measured no faster
// and was not kept: docs/performance.md.)
TEST_CASE("the step snapshot restores the material states after one, two or no stress updates") {
  testing::Environment env;
  Scene s = env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"correspondence", "type=\"bond_associated\""}, {"end_time", "1"}}, kLoading));
  Simulation& sim = *s.simulation;
  Model& m = sim.model;
  const double dt = sim.time_step;
  sim.integrator->initialize(m);
  for (int n = 0; n < 5; ++n) sim.integrator->step(m, dt);
  auto states = [&] {
    std::vector<double> all;
    for (const auto& mat : m.materials) all.insert(all.end(), mat.state.begin(), mat.state.end());
    return all;
  };
  const Fields start = fields_of(m);
  const std::vector<double> start_states = states();
  REQUIRE(start_states.size() > 1000);
  for (int updates = 0; updates <= 2; ++updates) {
    INFO(updates << " stress updates before the restore");
    StepSnapshot snapshot;
    snapshot.save(m);
    for (int k = 1; k <= updates; ++k) {
      for (std::size_t d = 0; d < m.displacement.size(); d += 2)  // a stretch along x, 0.1 % more each time
        m.displacement[d] += 1e-3 * m.reference_position[d];
      m.update_positions();
      m.compute_internal_force(dt);
      CHECK_FALSE(states() == start_states);  // the update wrote the states
    }
    snapshot.restore(m);
    CHECK(states() == start_states);
    CHECK(fields_of(m).point == start.point);
    CHECK(fields_of(m).P == start.P);
  }
}
