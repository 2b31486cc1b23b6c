// The pore fluid on the bond-associated formulation (modules/pore_fluid/bond_coupling.hpp,
// docs/theory.md 9.1): the fluid's volume change is the share-weighted mean of the bonds'
// and each bond carries the share-weighted mean pressure of its ends, so that the work the
// pressure does on the bonds is the work the fluid receives. Two consequences, checked here
// against quantities the test computes itself:
//  - undrained and undamped, a block keeps its energy: kinetic + skeleton (Hencky, summed
//    over the bonds with their weights) + fluid (sum_i V_i p_i^2 / 2M), to the time
//    integrator's O(dt^2) wobble. Taking the fluid's ln J from the point gradient instead
//    lets the pressure work on the bond motions the points do not see, and the energy
//    grows (measured before the fix: see the test);
//  - with flow, in a closed body the fluid content sum_i V_i p_i / M + alpha sum_q c_q ln J_q
//    (the bonds' volume, integrated like the solid's energy) is conserved to round-off.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/re_reference.hpp"
#include "periporo/simulation/simulation.hpp"
#include "periporo/simulation/step_snapshot.hpp"
#include "pore_fluid_scenes.hpp"
#include "scene_fixture.hpp"

using namespace periporo;
using periporo::testing::fluid_block_scene;

namespace {

const std::vector<double>& pressure(const Model& m) { return m.extra_fields.at("pore_pressure").values; }

// Hencky energy K/2 (ln J)^2 + G |dev ln V|^2 of F (plane strain: F33 = 1).
double hencky_energy(const Mat3& F, double K, double G) {
  const Eigen::SelfAdjointEigenSolver<Mat3> b(F * F.transpose());
  Vec3 e;
  for (int k = 0; k < 3; ++k) e[k] = 0.5 * std::log(b.eigenvalues()[k]);
  const double volumetric = e.sum();
  const Vec3 deviatoric = e - Vec3::Constant(volumetric / 3);
  return 0.5 * K * volumetric * volumetric + G * deviatoric.squaredNorm();
}

struct Energies {
  double kinetic = 0, skeleton = 0, fluid = 0;
  double total() const { return kinetic + skeleton + fluid; }
};

Energies energies(const Model& m, double K, double G, double M) {
  Energies e;
  const Size D = static_cast<Size>(m.dimension);
  for (Size i = 0; i < m.point_count(); ++i) {
    for (Size d = 0; d < D; ++d) e.kinetic += 0.5 * m.density[i] * m.volume[i] * std::pow(m.velocity[D * i + d], 2);
    e.fluid += m.volume[i] * pressure(m)[i] * pressure(m)[i] / (2 * M);
  }
  const auto& b = m.bond_integration;
  for (Size q = 0; q < b.size(); ++q) e.skeleton += b.weight[q] * hencky_energy(b.deformation_gradient[q], K, G);
  return e;
}

// An undamped run from the scene's initial velocity over `steps` steps: the largest change
// of kinetic + skeleton + fluid energy, and the fluid's largest part, both over the
// initial total.
struct EnergyDrift {
  double worst = 0, largest_fluid = 0;
};
EnergyDrift energy_drift(Simulation& sim, double K, double G, double M, int steps) {
  Model& m = sim.model;
  for (const auto& [dof, v] : sim.initial_velocity) m.velocity[dof] = v;
  sim.integrator->initialize(m);
  const Energies start = energies(m, K, G, M);
  REQUIRE(start.kinetic > 0);
  EnergyDrift d;
  for (int n = 0; n < steps; ++n) {
    sim.integrator->step(m, sim.time_step);
    const Energies now = energies(m, K, G, M);
    d.worst = std::max(d.worst, std::abs(now.total() - start.total()) / start.total());
    d.largest_fluid = std::max(d.largest_fluid, now.fluid / start.total());
  }
  return d;
}

}  // namespace

TEST_CASE("undrained on bonds, a free block keeps its energy: the pressure works only on the volume change the fluid sees") {
  // A stiff fluid (alpha^2 M = 45 K, example 2's ratio), a jittered lattice, and a
  // velocity that is half checkerboard (the motion the point gradient is blind to) and
  // half smooth; no damping, no flow.
  const double K = 1e7, G = 6e6, M = 4.5e8;
  testing::Environment env;
  Scene scene = env.build(fluid_block_scene(
      2, {{"formulation", "bond_associated"}, {"jitter", "0.3"}, {"density", "2000"},
          {"field", "permeability=\"0\" biot_modulus=\"4.5e8\""},
          {"extra", "<initial_velocity vx=\"0.02 * cos(31.4159265 * x) * cos(31.4159265 * y) + 0.02 * sin(3 * y)\" "
                    "vy=\"0.02 * cos(31.4159265 * x) * cos(31.4159265 * y) - 0.02 * sin(2 * x)\"/>\n"}}));
  const auto [worst, largest_fluid] = energy_drift(*scene.simulation, K, G, M, 3000);
  INFO("largest energy change " << worst << " of the initial energy; the fluid held up to " << largest_fluid);
  CHECK(largest_fluid > 0.01);  // the fluid takes part in the exchange
  // Velocity Verlet conserves a variational system's energy to O((omega dt)^2), bounded,
  // with no drift: measured 1.2e-3 here. The point-gradient coupling went unstable at
  // step 1299 of this test (a bond inverted).
  CHECK(worst < 0.01);
}

TEST_CASE("with flow on bonds, a closed body keeps sum V p / M + alpha sum_q c_q ln J_q to round-off") {
  testing::Environment env;
  Scene scene = env.build(fluid_block_scene(
      2, {{"formulation", "bond_associated"}, {"jitter", "0.2"},
          {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\" biot_coefficient=\"0.9\" "
                    "initial_pressure=\"2e4 * sin(3 * x) * cos(2 * y)\""},
          {"extra", "<initial_velocity vx=\"0.5 * sin(5 * y)\" vy=\"0.4 * cos(4 * x) * x\"/>\n"}}));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  REQUIRE(m.fields.at(0)->stable_time_step(m) < sim.time_step);  // sub-cycled
  for (const auto& [dof, v] : sim.initial_velocity) m.velocity[dof] = v;
  sim.integrator->initialize(m);
  const auto content = [&] {
    double total = 0, scale = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      total += m.volume[i] * pressure(m)[i] / 5e7;
      scale += m.volume[i] * std::abs(pressure(m)[i]) / 5e7;
    }
    const auto& b = m.bond_integration;
    for (Size q = 0; q < b.size(); ++q) total += 0.9 * b.weight[q] * std::log(b.deformation_gradient[q].determinant());
    return std::pair{total, scale};
  };
  const auto [start, scale] = content();
  double worst = 0, volume = 0;
  for (Size i = 0; i < m.point_count(); ++i) volume += m.volume[i];
  for (int n = 0; n < 200; ++n) {
    sim.integrator->step(m, sim.time_step);
    worst = std::max(worst, std::abs(content().first - start));
  }
  // The same round-off bound as the point formulation's test (test_pore_fluid.cpp).
  const double round_off = 200 * 2.2e-16 * (scale + 0.9 * volume);
  INFO("content change " << worst << ", round-off bound " << round_off);
  CHECK(worst < round_off);
}

namespace {

// volume="yielding" with a material that reports a yielding indicator but stays elastic:
// Drucker-Prager with c0 = 1e12 Pa (plane strain, phi = psi = 0), whose integration
// points carry zeta = factor(q) zeta_y, so that the share of pair p is min(1, factor).
constexpr Size kZeta = 6;  // Drucker-Prager's state: b^e (6), then zeta
constexpr double kShear = 6e6;

std::string yielding_fluid_scene(const std::string& field, const std::string& extra = "") {
  return fluid_block_scene(
      2, {{"formulation", "bond_associated\" volume=\"yielding"}, {"plugin", "drucker_prager"},
          {"material", "drucker_prager"}, {"shear", "6e6"}, {"jitter", "0.3"},
          {"material_extra", "cohesion=\"1e12\" friction_angle=\"0\" dilation_angle=\"0\" "
                             "matching=\"plane_strain_associated\""},
          {"field", field}, {"extra", extra}});
}

void set_indicators(Model& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1.5);  // a third of the bonds flow fully
  auto& mat = m.materials[0];
  for (Size q = 0; q < mat.integration_points.size(); ++q) mat.state[q * mat.state_stride + kZeta] = u(rng) * 1e12 / kShear;
}

}  // namespace

TEST_CASE("on bonds with volume=\"yielding\", a change of share at a fixed configuration moves no fluid, and the last step's shares are state") {
  // No flow. One step from the reference to a random deformation, then new shares and a
  // second step at the same positions: the bonds' ln J_q move by (a_new - a_old) times
  // ln(det Fbar / det F_b), which no motion made and the solid's force (exact at frozen
  // shares) does no work on, so the pressure must stay. Taken in full, the fluid would be
  // pumped by alpha M times their share-weighted mean (theory 9.1).
  testing::Environment env;
  Scene scene = env.build(yielding_fluid_scene("permeability=\"0\" biot_modulus=\"4.5e8\""));
  Model& m = scene.simulation->model;
  set_indicators(m, 3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Size k = 0; k < m.displacement.size(); ++k)
    m.displacement[k] = 0.03 * m.reference_position[k] * (k % 2 ? -0.5 : 1.0) + 0.02 * m.spacing * u(rng);
  m.update_positions();
  m.compute_internal_force(1e-4);
  const std::vector<double> moved = pressure(m);
  set_indicators(m, 11);
  m.compute_internal_force(1e-4);
  const auto& b = m.bond_integration;
  double largest = 0, change = 0, solid_volume_change = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    largest = std::max(largest, std::abs(moved[i]));
    change = std::max(change, std::abs(pressure(m)[i] - moved[i]));
  }
  for (Size q = 0; q < b.size(); ++q)
    solid_volume_change = std::max(
        solid_volume_change, std::abs(std::log(b.deformation_gradient[q].determinant() / b.previous_deformation_gradient[q].determinant())));
  INFO("largest |p| after the motion " << largest << " Pa; change at rest " << change
                                       << " Pa; largest change of a bond's ln J " << solid_volume_change);
  REQUIRE(largest > 1e4);
  REQUIRE(solid_volume_change > 1e-3);  // the shares did move the bonds' volume
  CHECK(change < 1e-9 * largest);

  // The shares and ln(Jbar / J_b) of the last step are state: a failed step that is undone
  // (StepSnapshot) gives them back, and re-referencing (F = 1) zeroes ln(Jbar / J_b).
  StepSnapshot snapshot;
  snapshot.save(m);
  const std::vector<double> shares = b.volume_share, mismatch = b.volume_mismatch;
  REQUIRE(std::any_of(mismatch.begin(), mismatch.end(), [](double v) { return std::abs(v) > 1e-3; }));
  set_indicators(m, 13);
  m.compute_internal_force(1e-4);
  REQUIRE(b.volume_share != shares);
  snapshot.restore(m);
  CHECK(b.volume_share == shares);
  CHECK(b.volume_mismatch == mismatch);
  re_reference(m);
  CHECK(std::all_of(b.volume_mismatch.begin(), b.volume_mismatch.end(), [](double v) { return v == 0.0; }));
}

TEST_CASE("undrained on bonds with volume=\"yielding\" at fixed shares, a free block keeps its energy") {
  // The energy test above, with every share of the volume from the ends between 0 and 1
  // and held (the material stays elastic): the pressure's part of the stress flows into
  // both the bond's and the ends' gradients, and the fluid must receive its work.
  const double K = 1e7, G = kShear, M = 4.5e8;
  testing::Environment env;
  Scene scene = env.build(yielding_fluid_scene(
      "permeability=\"0\" biot_modulus=\"4.5e8\"",
      "<initial_velocity vx=\"0.02 * cos(31.4159265 * x) * cos(31.4159265 * y) + 0.02 * sin(3 * y)\" "
      "vy=\"0.02 * cos(31.4159265 * x) * cos(31.4159265 * y) - 0.02 * sin(2 * x)\"/>\n"));
  set_indicators(scene.simulation->model, 5);
  const auto [worst, largest_fluid] = energy_drift(*scene.simulation, K, G, M, 3000);
  const auto& shares = scene.simulation->model.bond_integration.volume_share;
  REQUIRE(std::count_if(shares.begin(), shares.end(), [](double a) { return a > 0.05 && a < 0.95; }) > 100);
  INFO("largest energy change " << worst << " of the initial energy; the fluid held up to " << largest_fluid);
  CHECK(largest_fluid > 0.01);
  CHECK(worst < 0.01);  // the same bound as with the bond's own volume
}

TEST_CASE("on bonds with volume=\"yielding\" and the pore fluid, a restart continues bit for bit after the shares change") {
  const std::string xml = yielding_fluid_scene(
      "permeability=\"1e-9\" biot_modulus=\"4.5e8\"",
      "<initial_velocity vx=\"0.5 * sin(5 * y)\" vy=\"0.4 * cos(4 * x) * x\"/>\n");
  testing::Environment env;
  Scene first = env.build(xml);
  Model& m = first.simulation->model;
  set_indicators(m, 5);
  for (const auto& [dof, v] : first.simulation->initial_velocity) m.velocity[dof] = v;
  first.simulation->integrator->initialize(m);
  const double dt = first.simulation->time_step;
  for (int n = 0; n < 20; ++n) first.simulation->integrator->step(m, dt);
  const TemporaryDirectory scratch("periporo_fluid_yielding_restart");
  write_checkpoint(*first.simulation, xml, scratch.path() / "checkpoint.h5");
  Scene second = env.build(xml);
  Model& r = second.simulation->model;
  restore_checkpoint(*second.simulation, scratch.path() / "checkpoint.h5");
  // New shares in both (the state the next step takes them from): the restart must know
  // the last step's shares and ln(Jbar / J_b) to take the fluid's change at the new share.
  set_indicators(m, 9);
  set_indicators(r, 9);
  for (int n = 0; n < 10; ++n) {
    first.simulation->integrator->step(m, dt);
    second.simulation->integrator->step(r, dt);
  }
  CHECK(pressure(r) == pressure(m));
  CHECK(r.displacement == m.displacement);
  CHECK(r.bond_integration.volume_share == m.bond_integration.volume_share);
}
