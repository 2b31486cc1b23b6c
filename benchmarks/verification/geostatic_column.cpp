// Geostatic column (docs/theory.md 8.9, 6.4): 1 m wide, H = 10 m, rho = 2000 kg/m^3,
// g = 9.81, K0 = 0.5, stiff Drucker-Prager soil (phi = 30 deg, c = 50 kPa: elastic
// throughout); K0 initial stress, gravity, rollers (two-horizon layers held at u_x = 0)
// on both sides, fixed base. After equilibration (adaptive damping) the interior must
// keep sigma_yy = -rho g (H - y) and sigma_xx = K0 sigma_yy. Error: the worst interior
// (more than one horizon from the top and the base) |sigma_yy - analytic| / (rho g H).
#include <cmath>

#include "discretization.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {

Outcome geostatic_column(const Case& c) {
  const double W = 1, H = 10, rho = 2000, g = 9.81, K0 = 0.5;
  const double dx = W / c.resolution, layer = layer_thickness(c, dx);
  const std::string xml = substitute(R"(<periporo dimension="2" title="geostatic column">
  <plugins><plugin name="drucker_prager"/></plugins>
{discretization}  <materials>
    <material name="soil" type="drucker_prager" density="{rho}" youngs_modulus="1e8" poisson_ratio="{nu}" cohesion="5e4" friction_angle="30" dilation_angle="0" matching="plane_strain_non_associated"/>
  </materials>
  <bodies><body material="soil"><box lower="{left} {bottom}" upper="{right} {H}"/></body></bodies>
  <regions>
    <region name="sides"><union><box lower="{left_out} {bottom_out}" upper="0 {H_out}"/><box lower="{W} {bottom_out}" upper="{right_out} {H_out}"/></union></region>
    <region name="base"><box lower="{left_out} {bottom_out}" upper="{right_out} 0"/></region>
  </regions>
  <initial_stress type="geostatic" surface="{H}" K0="{K0}" gravity="{g}"/>
  <boundary_conditions>
    <boundary type="body_force" region="all" acceleration="0 -{g}"/>
    <boundary type="prescribed_displacement" region="sides" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="base" component="x" value="0"/>
    <boundary type="prescribed_displacement" region="base" component="y" value="0"/>
  </boundary_conditions>
{integrator}</periporo>
)", {{"discretization", discretization_xml(c, dx)}, {"integrator", integrator_xml(c, 1, "adaptive")},
     {"rho", number(rho)}, {"nu", number(c.poisson)}, {"left", number(-layer)}, {"right", number(W + layer)},
     {"bottom", number(-layer)}, {"H", number(H)}, {"H_out", number(H + 1)}, {"left_out", number(-layer - 1)},
     {"right_out", number(W + layer + 1)}, {"bottom_out", number(-layer - 1)}, {"W", number(W)},
     {"K0", number(K0)}, {"g", number(g)}});
  const Stopwatch clock;
  Scene scene = build_scene(xml, "geostatic_column.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::vector<Index> top;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i + 1] > H - dx) top.push_back(static_cast<Index>(i));
  const auto settlement = [&] {
    double sum = 0;
    for (Index i : top) sum += m.displacement[2 * i + 1];
    return -sum / static_cast<double>(top.size());
  };
  Outcome out;
  out.problem = "geostatic_column";
  out.measure = "worst interior sigma_yy error / (rho g H)";
  sim.integrator->initialize(m);
  out.steps = relax(sim, settlement, 1e-6, 200, 500'000, out.converged);
  out.wall_seconds = clock.seconds();
  double worst_v = 0, worst_h = 0;
  for (Size k = 0; k < m.point_count(); ++k) {
    const double x = m.reference_position[2 * k], y = m.reference_position[2 * k + 1];
    if (x < 0 || x > W || y < m.horizon || y > H - m.horizon) continue;
    const Mat3& s = m.piola_stress[k];  // F ~ 1: P ~ sigma to O(strain)
    const double analytic = -rho * g * (H - y);
    worst_v = std::max(worst_v, std::abs(s(1, 1) - analytic) / (rho * g * H));
    worst_h = std::max(worst_h, std::abs(s(0, 0) - K0 * analytic) / (rho * g * H));
  }
  double yielded = 0;
  std::vector<double> flag(m.point_count(), 0.0);
  m.material_output(0, 4, flag);  // per point (on bonds: the fraction of its bonds)
  for (double f : flag) yielded += f;
  out.error = worst_v;
  out.computed = settlement();
  out.analytic = 0;
  out.note = "sigma_xx error " + number(worst_h) + ", yielded " + number(yielded) + ", kinetic energy " +
             number(m.kinetic_energy()) + " J/m, top settlement " + number(settlement()) + " m";
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

}  // namespace periporo::verification
