// The energy ledger with damping: kinetic + stored + dissipated stays at its initial value
// (no external work here) while the damping removes most of the energy, for each kind of
// damping of the explicit integrator. Independent of the ledger: the kinetic and stored
// energies are recomputed from the state; only the dissipated part is the ledger's. The
// scheme is second order, so the balance holds to O(dt^2) of the energy: the bound, 1 %
// of the initial energy, is a tenth of what a first-order (or missing) accounting leaves.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

TEST_CASE("energy ledger: kinetic + stored + dissipated is conserved under mass, adaptive and local damping") {
  for (const char* damping : {"mass", "adaptive", "local"}) {
    testing::Environment env;
    SceneOptions options;
    options.overrides = {std::string("integrator.damping=") + damping, "integrator.end_time=1"};
    if (std::string(damping) == "mass") options.overrides.push_back("integrator.damping_coefficient=20");
    if (std::string(damping) == "local") options.overrides.push_back("integrator.damping_coefficient=0.3");
    Scene scene = env.build(testing::block_scene(2), options);
    Simulation& sim = *scene.simulation;
    Model& m = sim.model;
    for (Size i = 0; i < m.point_count(); ++i) {  // a smooth shear-and-stretch velocity field
      const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1];
      m.velocity[2 * i] = 1e-2 * std::sin(std::numbers::pi * y);
      m.velocity[2 * i + 1] = 1e-2 * std::cos(std::numbers::pi * x / 2);
    }
    m.energy.enabled = true;
    sim.integrator->initialize(m);
    const double e0 = m.kinetic_energy() + m.stored_energy();
    double worst = 0;
    for (int n = 0; n < 400; ++n) {
      sim.integrator->step(m, sim.time_step);
      const double total = m.kinetic_energy() + m.stored_energy() + m.energy.dissipated;
      worst = std::max(worst, std::abs(total - e0) / e0);
    }
    const double remaining = (m.kinetic_energy() + m.stored_energy()) / e0;
    INFO(damping << ": energy left " << remaining << ", dissipated " << m.energy.dissipated / e0
                 << " of E0, worst balance error " << worst);
    CHECK(remaining < 0.5);  // the damping did its work
    CHECK(m.energy.dissipated > 0);
    CHECK(worst < 0.01);
  }
}
