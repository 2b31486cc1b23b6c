// P-wave speed (docs/theory.md 8.4): a smooth velocity pulse (Gaussian, standard deviation
// s = 1 m) in a strip 30 m long and six cells high, laterally constrained (u_y = 0
// everywhere: uniaxial strain), elastic, undamped. It splits into two pulses moving at
// c_p = sqrt((K + 4G/3)/rho); the right-moving centroid (weighted by v_x^2) is tracked
// from t1 = 0.06 s to t2 = 0.24 s. Dispersion makes the error ~ (delta/s)^2.
#include <cmath>

#include "discretization.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {


Outcome wave_speed(const Case& c) {
  const double K = 1e6, G = 6e5, rho = 1000, s = 1.0, x0 = 10;
  const double dx = s / c.resolution;
  const std::string xml = substitute(R"(<periporo dimension="2" title="P-wave speed">
  <plugins><plugin name="elastic"/></plugins>
{discretization}  <materials><material name="m" type="hencky_elastic" density="{rho}" bulk_modulus="{K}" shear_modulus="{G}"/></materials>
  <bodies><body material="m"><box lower="0 0" upper="30 {h}"/></body></bodies>
  <boundary_conditions><boundary type="prescribed_displacement" region="all" component="y" value="0"/></boundary_conditions>
{integrator}</periporo>
)", {{"discretization", discretization_xml(c, dx)}, {"integrator", integrator_xml(c, 1, "none")},
     {"rho", number(rho)}, {"K", number(K)}, {"G", number(G)}, {"h", number(6 * dx)}});
  const Stopwatch clock;
  Scene scene = build_scene(xml, "wave_speed.xml");
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double z = (m.reference_position[2 * i] - x0) / s;
    m.velocity[2 * i] = 1e-3 * std::exp(-0.5 * z * z);
  }
  sim.integrator->initialize(m);
  const double energy0 = m.kinetic_energy() + m.stored_energy();
  const double t1 = 0.06, t2 = 0.24;
  double c1 = 0, drift = 0;
  Outcome out;
  while (m.time < t2 - 1e-12) {
    sim.integrator->step(m, std::min(sim.time_step, t2 - m.time));
    ++out.steps;
    if (c1 == 0 && m.time >= t1 - 1e-12) c1 = pulse_centroid(m, x0);
    drift = std::max(drift, std::abs(m.kinetic_energy() + m.stored_energy() - energy0) / energy0);
  }
  out.wall_seconds = clock.seconds();
  out.problem = "wave_speed";
  out.measure = "P-wave speed (m/s)";
  out.analytic = std::sqrt((K + 4 * G / 3) / rho);
  out.computed = (pulse_centroid(m, x0) - c1) / (m.time - t1);
  out.error = std::abs(out.computed - out.analytic) / out.analytic;
  out.note = "energy drift " + number(drift);
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

}  // namespace periporo::verification
