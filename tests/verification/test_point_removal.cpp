// An event that removes the points of a region (an excavation, a toe block eroded away:
// mechanics/bond_failure.hpp remove_points). A geostatic column on a fixed base is cut
// at mid-height during a damped stage: once it is at rest again the base carries the
// weight of the points that are left, which is a sum over the lattice independent of the
// code under test. The removed points stay where they were, bit for bit, carry no
// reaction, keep no intact bond to the body, and the ground profile no longer sees them.
// A restart after the removal continues bitwise as the uninterrupted run.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "modules/landslide/landslide_measures.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

const double g = 9.81, rho = 1000, cut = 2.0;  // the column's top is at 4 m; it is cut at 2 m

// A plane-strain column 1 m wide from y = -0.7 to 4 m on a fixed base (y < 0), rollers on
// the sides, K0 = 0.5 initial stress. A damped stage from t = -3 s; at t = -2 s the points
// above y = 2 m are removed; the stage must end at rest (out of balance below 1e-4).
// Short-range contact at r_c = 0.95 dx (an intact lattice feels none): the column
// rebounds by 1.2 cm once unloaded, into the reach of the removed row above the cut,
// which must repel nothing.
std::string cut_column(const std::string& correspondence, const std::string& checkpoint = "",
                       const std::string& end_time = "0.01") {
  const testing::ColumnSupports column = testing::column_supports();
  const std::string extra =
      "<regions>\n" + column.regions +
      "  <region name=\"top\"><box lower=\"-1 2\" upper=\"2 5\"/></region>\n"
      "</regions>\n"
      "<initial_stress type=\"geostatic\" surface=\"4\" K0=\"0.5\" region=\"all\"/>\n"
      "<stages><stage name=\"settle\" equilibrium_tolerance=\"1e-4\">\n"
      "  <integrator type=\"explicit_newmark\" end_time=\"3\" damping=\"adaptive\"/>\n"
      "</stage></stages>\n"
      "<boundary_conditions>\n" + column.boundaries +
      "  <boundary type=\"short_range_contact\" region=\"all\" radius=\"0.095\"/>\n"
      "</boundary_conditions>\n"
      "<events><event time=\"-2\" remove_region=\"top\"/></events>\n" + checkpoint;
  std::map<std::string, std::string> values = {{"lower", "0 -0.7"}, {"upper", "1 4"}, {"end_time", end_time},
                                               {"shear", "1e6"}, {"bulk", "2e6"}};
  if (correspondence.empty()) values["stabilization"] = "0.5";
  else values["correspondence"] = correspondence;
  return testing::block_scene(2, values, extra);
}

std::vector<Index> points_where(const Model& m, bool above_cut) {
  std::vector<Index> out;
  for (Size i = 0; i < m.point_count(); ++i)
    if ((m.reference_position[2 * i + 1] > cut) == above_cut) out.push_back(static_cast<Index>(i));
  return out;
}

}  // namespace

TEST_CASE("an event removes a region's points: the base then carries the weight of what is left") {
  const std::string formulation = GENERATE(std::string(""), std::string("type=\"bond_associated\""));
  INFO("formulation: " << (formulation.empty() ? "point, C_s = 0.5" : formulation));
  testing::Environment env;
  Scene scene = env.build(cut_column(formulation));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  const std::vector<Index> top = points_where(m, true);
  std::vector<double> at_removal;  // the removed points' displacement just after the event
  const TemporaryDirectory scratch("periporo_removal");
  sim.run(scratch.path(), [&](const Progress&) {
    if (at_removal.empty() && m.is_removed(top.front()))
      for (Index i : top) at_removal.insert(at_removal.end(), {m.displacement[2 * i], m.displacement[2 * i + 1]});
  });
  REQUIRE(sim.stage_reports.size() == 1);
  CHECK(sim.stage_reports.front().out_of_balance < 1e-4);  // the cut column came to rest

  // Every point above the cut, and only those, is removed.
  Size removed = 0;
  for (Size i = 0; i < m.point_count(); ++i) removed += m.is_removed(i) ? 1 : 0;
  CHECK(removed == top.size());
  for (Index i : top) CHECK(m.is_removed(i));

  // The base's vertical reaction is the weight of the points below the cut (rho g V each).
  double weight = 0;
  for (Index i : points_where(m, false)) weight += rho * g * m.volume[i];
  std::vector<Index> base;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i + 1] < 0) base.push_back(static_cast<Index>(i));
  const double reaction = m.reaction_force(base)[1];
  INFO("base reaction " << reaction << " N/m, weight below the cut " << weight << " N/m, of the whole column "
                        << weight + rho * g * m.volume[top.front()] * static_cast<double>(top.size()));
  // At rest to 1e-4 of the body force (RMS), the sum of the residuals is within 1e-3.
  CHECK(reaction == Approx(weight).epsilon(1e-3));

  // The removed points carry nothing and stay where they were taken out, bit for bit.
  const Vec3 carried = m.reaction_force(top);
  CHECK(carried.norm() == 0.0);
  REQUIRE(at_removal.size() == 2 * top.size());
  for (Size k = 0; k < top.size(); ++k) {
    CHECK(m.displacement[2 * top[k]] == at_removal[2 * k]);
    CHECK(m.displacement[2 * top[k] + 1] == at_removal[2 * k + 1]);
    CHECK(m.velocity[2 * top[k] + 1] == 0.0);
  }

  // No intact bond joins the two sides of the cut; every bond below it is intact.
  Size crossing = 0, lost_below = 0;
  for (Size i = 0; i < m.point_count(); ++i)
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Size j = m.bonds.neighbor[b];
      if (m.is_removed(i) != m.is_removed(j) && m.bonds.weight[b] != 0.0) ++crossing;
      if (!m.is_removed(i) && !m.is_removed(j) && m.bonds.weight[b] == 0.0) ++lost_below;
    }
  CHECK(crossing == 0);
  CHECK(lost_below == 0);

  // The ground is the cut: the profile's highest top is the top row below it.
  const SurfaceProfile profile = surface_profile(m, 0.0, 1.0, 0.1);
  double highest = -1;
  for (double h : profile.height) highest = std::max(highest, h);
  // (It rebounds once unloaded: rho g (4 m - 2 m) / (K + 4G/3) over 2.7 m is 1.6 cm.)
  CHECK(highest == Approx(cut).margin(0.03));
}

TEST_CASE("a restart after a removal continues as the uninterrupted run") {
  testing::Environment env;
  const std::string xml = cut_column("type=\"bond_associated\"", "<checkpoint at=\"0.01\"/>\n", "0.02");
  Scene first = env.build(xml);
  const TemporaryDirectory scratch("periporo_removal_restart");
  first.simulation->run(scratch.path());
  Scene second = env.build(xml);
  restore_checkpoint(*second.simulation, scratch.path() / "checkpoint.h5");
  RunControl control;
  control.resume = true;
  second.simulation->run(scratch.path(), {}, control);
  const Model& a = first.simulation->model;
  const Model& b = second.simulation->model;
  CHECK(b.removed == a.removed);
  CHECK(b.bonds.weight == a.bonds.weight);
  CHECK(b.displacement == a.displacement);
  CHECK(b.velocity == a.velocity);
}

TEST_CASE("events: a removal names one known region, not the whole body, once") {
  testing::Environment env;
  const std::string xml = cut_column("");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = xml;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  CHECK_THROWS_WITH(env.build(with("remove_region=\"top\"", "remove_region=\"tops\"")),
                    Catch::Contains("unknown region 'tops'") && Catch::Contains("did you mean 'top'"));
  CHECK_THROWS_WITH(env.build(with("remove_region=\"top\"", "remove_region=\"all\"")),
                    Catch::Contains("would remove the whole body"));
  CHECK_THROWS_WITH(env.build(with("remove_region=\"top\"", "remove_region=\"top\" remove_boundary=\"x\"")),
                    Catch::Contains("takes one of remove_boundary") && Catch::Contains("test.xml:"));
  // The sub-family gradient cannot lose bonds (docs/theory.md 3.8).
  CHECK_THROWS_WITH(env.build(cut_column("type=\"bond_associated\" gradient=\"sub_family\"")),
                    Catch::Contains("does not take <bond_failure> or an <event> that removes points"));
  CHECK_THROWS_WITH(env.build(with("<event time=\"-2\" remove_region=\"top\"/>", "<event time=\"-2\"/>")),
                    Catch::Contains("takes one of remove_boundary"));
  CHECK_THROWS_WITH(env.build(with("<event time=\"-2\" remove_region=\"top\"/>",
                                   "<event time=\"-2\" remove_region=\"top\"/><event time=\"-1\" remove_region=\"top\"/>")),
                    Catch::Contains("'top' is removed twice"));
}
