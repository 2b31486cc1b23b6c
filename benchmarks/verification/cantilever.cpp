// Cantilever (docs/theory.md 8.7). Plane strain, small-strain linear elasticity, L = 10 m,
// h = 1 m, E = 10 MPa, end shear P = 100 N/m as a traction on the end column of points,
// clamped by a two-horizon layer held at u = 0. Timoshenko:
//   w = P L^3 / (3 E' I) + P L / (kappa mu A), E' = E / (1 - nu^2), I = h^3/12, A = h,
//   kappa = 5/6.
// The beam formula itself differs from plane elasticity with a fully clamped end by
// O((h/L)^2) ~ 1 % (the clamp restrains the section's Poisson contraction and warping),
// which is the floor of the measurable error.
#include "discretization.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {

Outcome cantilever(const Case& c) {
  const double L = 10, h = 1, E = 1e7, nu = c.poisson, P = 100;
  const double dx = h / c.resolution, layer = layer_thickness(c, dx);
  const std::string xml = substitute(R"(<periporo dimension="2" title="cantilever">
  <plugins><plugin name="elastic"/></plugins>
{discretization}  <materials><material name="steelish" type="linear_elastic" density="1000" youngs_modulus="{E}" poisson_ratio="{nu}"/></materials>
  <bodies><body material="steelish"><box lower="{clamp} -0.5" upper="{L} 0.5"/></body></bodies>
  <regions>
    <region name="clamp"><box lower="{clamp_out} -1" upper="0 1"/></region>
    <region name="tip"><box lower="{tip} -1" upper="{L_out} 1"/></region>
  </regions>
  <boundary_conditions>
    <boundary type="prescribed_displacement" region="clamp" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="clamp" component="y" value="0"/>
    <boundary type="traction" region="tip" traction="0 {t}"/>
  </boundary_conditions>
{integrator}</periporo>
)", {{"discretization", discretization_xml(c, dx)}, {"integrator", integrator_xml(c, 1, "adaptive")},
     {"E", number(E)}, {"nu", number(nu)}, {"clamp", number(-layer)}, {"clamp_out", number(-layer - 1)},
     {"L", number(L)}, {"L_out", number(L + 1)}, {"tip", number(L - dx)}, {"t", number(-P / h)}});
  const Stopwatch clock;
  Scene scene = build_scene(xml, "cantilever.xml");
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  std::vector<Index> tip;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i] > L - dx) tip.push_back(static_cast<Index>(i));
  const auto deflection = [&] {
    double sum = 0;
    for (Index i : tip) sum += m.displacement[2 * i + 1];
    return -sum / static_cast<double>(tip.size());
  };
  Outcome out;
  out.problem = "cantilever";
  out.measure = "tip deflection (m)";
  sim.integrator->initialize(sim.model);
  out.steps = relax(sim, deflection, 1e-6, 500, 2'000'000, out.converged);
  out.wall_seconds = clock.seconds();
  const double Ep = E / (1 - nu * nu), mu = E / (2 * (1 + nu)), I = h * h * h / 12;
  out.analytic = P * L * L * L / (3 * Ep * I) + P * L / (5.0 / 6.0 * mu * h);
  out.computed = deflection();
  out.error = std::abs(out.computed - out.analytic) / out.analytic;
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

}  // namespace periporo::verification
