// Elastic wave speed (docs/theory.md 8.4): in a laterally constrained strip (u_y = 0
// everywhere: uniaxial strain) a smooth velocity pulse splits into two pulses that
// travel at c_p = sqrt((K + 4G/3)/rho). The pulse is 4.5 horizons wide (standard
// deviation), so dispersion (error ~ (k delta)^2) stays well under 1 %. Undamped, the
// total energy (kinetic + stored, stabilisation included) is conserved.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "problem.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

using verification::pulse_centroid;

TEST_CASE("a pulse in a laterally constrained strip travels at the P-wave speed") {
  const double K = 1e6, G = 6e5, rho = 1000;
  const double c_p = std::sqrt((K + 4 * G / 3) / rho);
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(
      2, {{"spacing", "0.05"}, {"upper", "40 0.4"}, {"stabilization", "0.5"}},
      "<boundary_conditions><boundary type=\"prescribed_displacement\" region=\"all\" "
      "component=\"y\" value=\"0\"/></boundary_conditions>\n"));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  const double x0 = 10.0, width = 4.5 * m.horizon, v0 = 1e-3;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double s = (m.reference_position[2 * i] - x0) / width;
    m.velocity[2 * i] = v0 * std::exp(-0.5 * s * s);
  }
  sim.integrator->initialize(m);
  const double initial_energy = m.kinetic_energy() + m.stored_energy();
  const double t1 = 0.06, t2 = 0.30;  // after the two pulses separate; before the ends
  double c1 = 0, worst_drift = 0;
  while (m.time < t2 - 1e-12) {
    sim.integrator->step(m, std::min(sim.time_step, t2 - m.time));
    if (c1 == 0 && m.time >= t1 - 1e-12) c1 = pulse_centroid(m, x0);
    const double energy = m.kinetic_energy() + m.stored_energy();
    worst_drift = std::max(worst_drift, std::abs(energy - initial_energy) / initial_energy);
  }
  const double speed = (pulse_centroid(m, x0) - c1) / (m.time - t1);
  INFO("measured " << speed << " m/s, analytic " << c_p << " m/s, energy drift " << worst_drift);
  CHECK(std::abs(speed - c_p) / c_p < 0.01);
  CHECK(worst_drift < 1e-3);
}
