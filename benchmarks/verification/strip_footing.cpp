// Prandtl strip footing (docs/theory.md 8.6): plane strain, weightless von Mises soil
// (Drucker-Prager a1 = 0, a2 = sqrt 3, a3 = 0: k = c), c = 10 kPa, E = 10 MPa; rough
// rigid footing of width B = 1 m (a two-horizon block of points above the surface, both
// displacement components prescribed) pushed down 0.04 B on a smooth ramp over 0.5 s
// (about 20 transit times of a P-wave across the 5 B x 3 B domain); rollers on the
// sides, a fixed base. With Case::soil_strength_footing the footing's points are the
// soil's material (the bonds that cross the interface then yield like the soil's: a
// rough interface of adhesion c, as in Prandtl's solution; an elastic footing's half of
// those bonds never yields and adds strength inside a horizon of the edge). Limit pressure q_u = (2 + pi) c; the measured value is the mean
// footing pressure (support reaction / B) at the end.
#include <cmath>

#include "discretization.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {

Outcome strip_footing(const Case& c) {
  const double B = 1, W = 5 * B, H = 3 * B, cohesion = 1e4, settlement = 0.04 * B, T = 0.5;
  const double dx = B / c.resolution, layer = layer_thickness(c, dx);
  const std::string xml = substitute(R"(<periporo dimension="2" title="Prandtl strip footing">
  <plugins><plugin name="elastic"/><plugin name="drucker_prager"/></plugins>
{discretization}  <materials>
    <material name="clay" type="drucker_prager" density="1000" youngs_modulus="1e7" poisson_ratio="{nu}" cohesion="{c}" a1="0" a2="1.7320508075688772" a3="0"/>
    <material name="footing" type="{footing_type}" density="1000" youngs_modulus="1e7" poisson_ratio="{nu}"{footing_strength}/>
  </materials>
  <bodies>
    <body material="footing"><box lower="{fl} 0" upper="{fr} {layer}"/></body>
    <body material="clay"><box lower="{left} {bottom}" upper="{right} 0"/></body>
  </bodies>
  <regions>
    <region name="footing"><box lower="{fl} 0" upper="{fr} {top}"/></region>
    <region name="sides"><union><box lower="{left_out} {bottom_out}" upper="{wl} 1"/><box lower="{wr} {bottom_out}" upper="{right_out} 1"/></union></region>
    <region name="base"><box lower="{left_out} {bottom_out}" upper="{right_out} {h}"/></region>
  </regions>
  <boundary_conditions>
    <boundary type="prescribed_displacement" region="footing" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="footing" component="y" value="{s}" time_function="smooth_ramp" ramp_time="{T}"/>
    <boundary type="prescribed_displacement" region="sides" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="base" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="base" component="y" value="0"/>
  </boundary_conditions>
{integrator}</periporo>
)", {{"discretization", discretization_xml(c, dx)}, {"integrator", integrator_xml(c, T, "adaptive")},
     {"nu", number(c.poisson)}, {"c", number(cohesion)},
     {"footing_type", c.soil_strength_footing ? "drucker_prager" : "linear_elastic"},
     {"footing_strength", c.soil_strength_footing ? " cohesion=\"" + number(cohesion) + "\" a1=\"0\" a2=\"1.7320508075688772\" a3=\"0\"" : ""}, {"fl", number(-B / 2)}, {"fr", number(B / 2)},
     {"layer", number(layer)}, {"top", number(layer + 1)}, {"left", number(-W / 2 - layer)},
     {"right", number(W / 2 + layer)}, {"bottom", number(-H - layer)}, {"left_out", number(-W / 2 - layer - 1)},
     {"right_out", number(W / 2 + layer + 1)}, {"bottom_out", number(-H - layer - 1)}, {"wl", number(-W / 2)},
     {"wr", number(W / 2)}, {"h", number(-H)}, {"s", number(-settlement)}, {"T", number(T)}});
  const Stopwatch clock;
  Scene scene = build_scene(xml, "strip_footing.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::vector<Index> footing;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i + 1] > 0 && std::abs(m.reference_position[2 * i]) < B / 2)
      footing.push_back(static_cast<Index>(i));
  Outcome out;
  out.problem = "strip_footing";
  out.measure = "footing pressure at s = 0.04 B (Pa)";
  sim.integrator->initialize(m);
  double peak = 0;
  while (m.time < T - 1e-12) {
    sim.integrator->step(m, std::min(sim.time_step, T - m.time));
    ++out.steps;
    peak = std::max(peak, -m.reaction_force(footing).y() / B);
  }
  out.wall_seconds = clock.seconds();
  out.analytic = (2 + M_PI) * cohesion;
  out.computed = -m.reaction_force(footing).y() / B;  // the support holds the footing up against the soil
  out.error = std::abs(out.computed - out.analytic) / out.analytic;
  out.note = "peak " + number(std::round(peak)) + " Pa";
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

}  // namespace periporo::verification
