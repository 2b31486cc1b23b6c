// The split stabilisation modulus (docs/design.md, Stabilisation): shear penalty on z
// plus an elastic penalty on the bond-length mismatch |Y| - |F xi|. Checked against
// independent facts: its force is minus the gradient of the stored energy it reports
// (central finite differences of the total energy), it vanishes for affine motion
// (interior patch force), and an undamped nearly incompressible block conserves
// energy with it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

Scene nearly_incompressible_block(testing::Environment& env, int D) {
  std::string xml = testing::block_scene(
      D, {{"stabilization", "0.5"}, {"bulk", "5e7"}, {"shear", "1e6"}, {"upper", D == 2 ? "1.2 1.2" : "0.8 0.8 0.8"},
          {"time_step", "auto"}, {"end_time", "0.05"}});
  xml.replace(xml.find("<stabilization coefficient=\"0.5\"/>"), 34, "<stabilization coefficient=\"0.5\" modulus=\"split\"/>");
  return env.build(xml);
}

void perturb(Model& m, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Size k = 0; k < m.displacement.size(); ++k) m.displacement[k] = u(rng);
  m.update_positions();
}

double total_energy(Model& m) {
  m.update_positions();
  m.compute_internal_force(0.0);
  return m.stored_energy();
}

}  // namespace

TEST_CASE("split stabilisation: the force is minus the gradient of the stored energy") {
  for (int D : {2, 3}) {
    testing::Environment env;
    Scene scene = nearly_incompressible_block(env, D);
    Model& m = scene.simulation->model;
    REQUIRE(!m.stabilization_stretch_ratio.empty());
    perturb(m, 0.02 * m.spacing, 7);
    total_energy(m);
    const std::vector<double> L = m.force_density;
    double worst = 0, scale = 0;
    for (double f : L) scale = std::max(scale, std::abs(f));
    const double h = 1e-6 * m.spacing;
    for (Size k = 0; k < m.displacement.size(); k += m.displacement.size() / 23) {
      const Size i = k / static_cast<Size>(D);
      const double u0 = m.displacement[k];
      m.displacement[k] = u0 + h;
      const double plus = total_energy(m);
      m.displacement[k] = u0 - h;
      const double minus = total_energy(m);
      m.displacement[k] = u0;
      const double gradient = (plus - minus) / (2 * h);
      worst = std::max(worst, std::abs(gradient + L[k] * m.volume[i]) / (scale * m.volume[i]));
    }
    INFO("D = " << D << ": worst |dE/du + L V| / (max|L| V) = " << worst);
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("split stabilisation: no force from affine motion") {
  for (int D : {2, 3}) {
    testing::Environment env;
    Scene scene = nearly_incompressible_block(env, D);
    Model& m = scene.simulation->model;
    Mat3 F0 = Mat3::Identity();
    F0(0, 0) = 1.04, F0(0, 1) = 0.03, F0(1, 0) = -0.02, F0(1, 1) = 0.97;
    for (Size i = 0; i < m.point_count(); ++i) {
      const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
      const Vec3 x = F0 * X;
      for (int d = 0; d < D; ++d) m.displacement[static_cast<Size>(D) * i + static_cast<Size>(d)] = x[d] - X[d];
    }
    m.update_positions();
    m.compute_internal_force(0.0);
    double P = 0, worst = 0;
    for (const Mat3& s : m.piola_stress) P = std::max(P, s.norm());
    const Vec3 upper = D == 2 ? Vec3(1.2, 1.2, 0) : Vec3(0.8, 0.8, 0.8);
    for (Size i = 0; i < m.point_count(); ++i)
      if (testing::is_interior(m, static_cast<Index>(i), 2 * m.horizon + 1e-9, Vec3::Zero(), upper))
        worst = std::max(worst, m.point_vector(m.force_density, static_cast<Index>(i)).norm() * m.horizon / P);
    INFO("D = " << D << ": interior |L| delta / |P| = " << worst);
    CHECK(worst < 1e-10);
    CHECK(m.stabilization_energy() < 1e-20 * m.stored_energy() + 1e-30);
  }
}

TEST_CASE("split stabilisation: an undamped nearly incompressible block conserves energy") {
  testing::Environment env;
  Scene scene = nearly_incompressible_block(env, 2);
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.05);
  for (double& v : m.velocity) v = n(rng);  // every mode, zero-energy candidates included
  sim.integrator->initialize(m);
  const double initial = m.kinetic_energy() + m.stored_energy();
  // A quarter of the automatic step: velocity Verlet's bounded energy error scales with
  // (omega dt)^2, and random velocities excite the highest modes. A non-variational
  // force would show as a secular drift: compare the first and the last 2000 steps.
  const double dt = sim.time_step / 4;
  double early = 0, late = 0;
  for (int s = 0; s < 8000; ++s) {
    sim.integrator->step(m, dt);
    const double error = std::abs(m.kinetic_energy() + m.stored_energy() - initial) / initial;
    (s < 2000 ? early : late) = std::max(s < 2000 ? early : late, s < 2000 || s >= 6000 ? error : 0.0);
  }
  INFO("energy error: first 2000 steps " << early << ", last 2000 " << late << " (dt " << dt << " s)");
  CHECK(early < 1e-2);
  CHECK(late < 1e-2);
  CHECK(late < 3 * early + 1e-4);
}
