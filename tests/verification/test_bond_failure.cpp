// Bond failure by critical stretch: a plane-strain bar pulled at one end breaks once
// its strain passes s_c, and then carries no load; a bar compressed as far breaks no
// bond; a point's damage is the share of its family's volume cut off. The bar is pulled slowly (end speed 0.1 m/s on a 1 m bar, far below the wave
// speed), so its strain is nearly uniform until it breaks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "modules/output/point_fields.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/interfaces/integrator.hpp"
#include "periporo/mechanics/bond_failure.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

struct Pull {
  double first_break_strain = -1;  // end displacement / L when the first bond broke
  double peak_force = 0;
  double late_mean_force = 0;  // mean over t > 0.3 s (the free pieces ring)
  Size broken = 0;
};

const char* const kBondAssociated = "type=\"bond_associated\"";

// formulation: "" for the point formulation (C_s 0.5), or <correspondence> attributes.
std::string bar_scene(double speed, double critical_stretch, const std::string& formulation = "") {
  const std::string extra =
      "<bond_failure critical_stretch=\"" + std::to_string(critical_stretch) + "\"/>\n"
      "<regions>\n"
      "  <region name=\"left\"><box lower=\"-1 -1\" upper=\"0 1\"/></region>\n"
      "  <region name=\"right\"><box lower=\"1 -1\" upper=\"2 1\"/></region>\n"
      "</regions>\n<boundary_conditions>\n"
      "  <boundary type=\"prescribed_displacement\" region=\"left\" component=\"x\" value=\"0\"/>\n"
      "  <boundary type=\"prescribed_displacement\" region=\"left\" component=\"y\" value=\"0\"/>\n"
      "  <boundary type=\"prescribed_velocity\" region=\"right\" component=\"x\" value=\"" + std::to_string(speed) +
      "\" time_function=\"smooth_ramp\" ramp_time=\"0.01\"/>\n"
      "  <boundary type=\"prescribed_displacement\" region=\"right\" component=\"y\" value=\"0\"/>\n"
      "</boundary_conditions>\n";
  // Bar 0 <= x <= 1 plus two-horizon layers (0.35 m at dx = 0.05) at both ends.
  return testing::block_scene(
      2, {{"lower", "-0.35 0"}, {"upper", "1.35 0.2"}, {"spacing", "0.05"}, {"stabilization", "0.5"},
          {"correspondence", formulation}}, extra);
}

Pull pull(double speed, double critical_stretch, double end_time, const std::string& formulation = "") {
  testing::Environment env;
  Scene scene = env.build(bar_scene(speed, critical_stretch, formulation));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::vector<Index> right;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i] > 1) right.push_back(static_cast<Index>(i));
  sim.integrator->initialize(m);
  Pull p;
  long late_steps = 0;
  while (m.time < end_time) {
    sim.integrator->step(m, sim.time_step);
    const double force = m.reaction_force(right).x();
    p.peak_force = std::max(p.peak_force, std::abs(force));
    if (m.time > 0.3) {
      p.late_mean_force += force;
      ++late_steps;
    }
    if (p.first_break_strain < 0 && m.broken_bonds > 0) p.first_break_strain = m.displacement[2 * right.front()];
  }
  p.broken = m.broken_bonds;
  p.late_mean_force /= static_cast<double>(late_steps);
  return p;
}

}  // namespace

TEST_CASE("a bar pulled past the critical stretch breaks and unloads") {
  for (const std::string formulation : {"", kBondAssociated}) {
  const double sc = 0.01;
  // The bar breaks at t ~ 0.06 s; the free pieces then ring with a period of about
  // 4 L / c_p = 0.13 s, so the mean load is taken over t = 0.3-0.7 s (three periods).
  const Pull p = pull(0.1, sc, 0.7, formulation);
  INFO("formulation " << (formulation.empty() ? "point" : formulation) << ": "
       << "first break at strain " << p.first_break_strain << ", peak force " << p.peak_force
                                << " N/m, mean force after t = 0.3 s " << p.late_mean_force
                                << " N/m, broken bond directions " << p.broken);
  REQUIRE(p.broken > 0);
  // Bonds along the bar stretch like the bar: the first break comes at a strain near s_c,
  // earlier where the strain concentrates at the kink next to a rigid layer (measured
  // 0.59 s_c: bonds there stretch 1.7 times the mean strain).
  CHECK(p.first_break_strain > 0.4 * sc);
  CHECK(p.first_break_strain < 1.05 * sc);
  // Cut through: the pieces ring (undamped) but carry no mean load.
  CHECK(std::abs(p.late_mean_force) < 0.02 * p.peak_force);
  }
}

TEST_CASE("a bar compressed as far breaks no bond") {
  for (const std::string formulation : {"", kBondAssociated}) {
    const Pull p = pull(-0.1, 0.01, 0.2, formulation);
    INFO("formulation " << formulation << ": broken bond directions " << p.broken);
    CHECK(p.broken == 0);
  }
}

TEST_CASE("broken bonds survive a checkpoint and restart") {
  for (const std::string formulation : {"", kBondAssociated}) {
  INFO("formulation " << (formulation.empty() ? "point" : formulation));
  testing::Environment env;
  const std::string xml = bar_scene(0.1, 0.01, formulation);
  Scene first = env.build(xml);
  Model& m = first.simulation->model;
  first.simulation->integrator->initialize(m);
  while (m.broken_bonds == 0 || m.time < 0.1) first.simulation->integrator->step(m, first.simulation->time_step);
  const TemporaryDirectory scratch("periporo_bond_failure");
  const auto file = scratch.path() / "checkpoint.h5";
  write_checkpoint(*first.simulation, xml, file);
  Scene second = env.build(xml);
  Model& r = second.simulation->model;
  restore_checkpoint(*second.simulation, file);
  CHECK(r.broken_bonds == m.broken_bonds);
  CHECK(r.bonds.weight == m.bonds.weight);
  CHECK(r.shape_tensor_inverse == m.shape_tensor_inverse);
  CHECK(r.detached == m.detached);
  // One more step from each gives the same state.
  first.simulation->integrator->step(m, first.simulation->time_step);
  second.simulation->integrator->step(r, second.simulation->time_step);
  CHECK(r.displacement == m.displacement);
  CHECK(r.bond_integration.weight == m.bond_integration.weight);
  CHECK(r.bond_integration.piola_stress == m.bond_integration.piola_stress);
  }
}

TEST_CASE("damage is the share of a family's neighbour volume cut off by broken bonds") {
  // Break every bond across the line x = 0.52 of a jittered block by hand: a point's
  // damage must then be the volume of its neighbours on the other side over that of its
  // whole family, counted here from the reference positions (not from the weights), and
  // the output field "damage" must be that number.
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(2, {{"upper", "1 0.6"}, {"jitter", "0.3"}}));
  Model& m = scene.simulation->model;
  // Unequal volumes (damage reads nothing else of them), so that the share is a share of
  // volume and not of the number of bonds.
  for (Size i = 0; i < m.point_count(); ++i) m.volume[i] *= 1.0 + 0.5 * std::sin(3.0 * static_cast<double>(i));
  const double cut = 0.52;
  const auto side = [&](Size i) { return m.reference_position[2 * i] < cut; };
  for (Size i = 0; i < m.point_count(); ++i)
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b)
      if (side(i) != side(static_cast<Size>(m.bonds.neighbor[b]))) m.bonds.weight[b] = 0.0;
  std::vector<double> field;
  for (const auto& f : available_point_fields(m))
    if (f.name == "damage") f.fill(m, field);
  REQUIRE(field.size() == m.point_count());
  double worst = 0, largest = 0;
  Size intact = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    double across = 0, family = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Size j = static_cast<Size>(m.bonds.neighbor[b]);
      family += m.volume[j];
      if (side(i) != side(j)) across += m.volume[j];
    }
    const double expected = across / family;
    worst = std::max({worst, std::abs(damage(m, i) - expected), std::abs(field[i] - expected)});
    largest = std::max(largest, expected);
    if (std::abs(m.reference_position[2 * i] - cut) > m.horizon) {
      CHECK(damage(m, i) == 0.0);  // beyond a horizon from the cut no bond crosses it
      ++intact;
    }
  }
  INFO("largest damage " << largest << ", worst error " << worst << ", " << intact << " points a horizon away");
  CHECK(largest > 0.3);  // the points on the cut lose nearly half their family
  CHECK(largest < 0.6);
  CHECK(worst < 1e-14);
  CHECK(intact > 0);
}
