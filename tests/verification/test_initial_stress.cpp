// A uniform initial stress (docs/theory.md 6.4) in Hencky, Drucker-Prager and linear blocks, point
// and bond-associated: at F = 1 every integration point holds it exactly (the Hencky
// inverse b_0 = exp(2 eps_0) reproduces tau_0), the interior of a uniform lattice is in
// equilibrium, and an affine deformation followed by re-referencing keeps the stress
// (b_0 <- b).
#include <catch2/catch.hpp>

#include "periporo/simulation/model.hpp"
#include "periporo/simulation/re_reference.hpp"
#include "material_fixture.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kSoil =
    "cohesion=\"2e5\" friction_angle=\"30\" dilation_angle=\"0\" matching=\"outer_cone\"";
}  // namespace

TEST_CASE("a uniform initial stress is held exactly at F = 1, in equilibrium inside, and kept by re-referencing") {
  Mat3 sigma0;  // Pa, inside the cone of kSoil (mean -60 kPa)
  sigma0 << -80e3, 12e3, 0, 12e3, -50e3, 0, 0, 0, -50e3;
  const std::string initial = "<initial_stress type=\"uniform\" stress=\"-80e3 -50e3 -50e3 12e3\"/>\n";
  for (const char* material : {"hencky_elastic", "drucker_prager", "linear_elastic"}) {
    for (const char* correspondence : {"", "<correspondence type=\"bond_associated\"/>"}) {
      std::map<std::string, std::string> setting = {{"material", material}, {"upper", "2 2"}};
      if (std::string(material) == "drucker_prager")
        setting.insert({{"plugin", "drucker_prager"}, {"material_extra", kSoil}});
      if (*correspondence) setting["correspondence"] = "type=\"bond_associated\"";
      testing::Environment env;
      Scene scene = env.build(testing::block_scene(2, setting, initial));
      Model& m = scene.simulation->model;
      m.compute_internal_force(0.0);
      INFO(material << (*correspondence ? ", bond-associated" : ", point"));
      double worst = 0, worst_force = 0;
      Size interior = 0;
      for (Size i = 0; i < m.point_count(); ++i) {
        worst = std::max(worst, (m.piola_stress[i] - sigma0).norm() / sigma0.norm());
        const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
        // The force reaches the neighbours' families: 2 horizons from the surface are
        // affected with the point formulation, 3 with the bond-associated one (theory 3.2).
        const double inner = (*correspondence ? 3 : 2) * m.horizon;
        if (X.x() > inner && X.x() < 2 - inner && X.y() > inner && X.y() < 2 - inner)
          worst_force = std::max(worst_force, m.point_vector(m.force_density, static_cast<Index>(i)).norm() *
                                                  m.horizon / sigma0.norm()),
          ++interior;
      }
      REQUIRE(interior > 0);
      CHECK(worst < 1e-12);
      CHECK(worst_force < 1e-10);
      // A small affine stretch, then the deformed state becomes the reference.
      Mat3 F = Mat3::Identity();
      F(0, 0) = 1.002;
      F(0, 1) = 0.001;
      for (Size i = 0; i < m.point_count(); ++i) {
        const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
        const Vec3 u = F * X - X;
        for (int d = 0; d < 2; ++d) m.displacement[2 * i + d] = u[d];
      }
      m.update_positions();
      m.compute_internal_force(1e-3);
      // What re-referencing keeps: tau (finite strain), or sigma = P (small strain).
      const bool small_strain = std::string(material) == "linear_elastic";
      const Mat3 tau = m.piola_stress[0] * (small_strain ? Mat3(Mat3::Identity()) : Mat3(m.deformation_gradient[0].transpose()));
      CHECK((tau - sigma0).norm() > 1e-4 * sigma0.norm());  // the stretch changed the stress
      re_reference(m);
      m.update_positions();
      m.compute_internal_force(1e-3);
      double kept = 0;
      for (Size i = 0; i < m.point_count(); ++i) kept = std::max(kept, (m.piola_stress[i] - tau).norm() / tau.norm());
      CHECK(kept < 1e-10);
    }
  }
}

TEST_CASE("linear elasticity with an initial stress: P = sigma_0 + C : eps derives from its stored energy") {
  const auto model = testing::make_material("elastic", "linear_elastic", {{"bulk_modulus", "1e6"}, {"shear_modulus", "6e5"}});
  std::vector<double> state(12);
  model->initialize_state(state.data(), 1);
  Mat3 sigma0;
  sigma0 << -8e4, 1.2e4, 3e3, 1.2e4, -5e4, -2e3, 3e3, -2e3, -4e4;
  REQUIRE(model->set_initial_stress(state.data(), sigma0).empty());
  const auto evaluate = [&](const Mat3& F, Mat3& P) {
    const Index point = 0;
    const Mat3 F_old = Mat3::Identity();
    std::vector<double> s = state;
    StressUpdate batch;
    batch.points = &point;
    batch.count = 1;
    batch.F_old = &F_old;
    batch.F_new = &F;
    batch.P = &P;
    batch.state = s.data();
    batch.state_stride = 12;
    double energy = 0;
    model->update_stress(batch);
    REQUIRE(model->stored_energy(batch, &energy));
    return energy;
  };
  Mat3 F;
  F << 1.003, 0.002, -0.001, 0.0005, 0.998, 0.0015, 0.001, -0.002, 1.001;
  Mat3 P;
  evaluate(F, P);
  const double h = 1e-6;
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Mat3 plus = F, minus = F, unused;
      plus(i, j) += h;
      minus(i, j) -= h;
      // W is quadratic in F: the central difference is exact but for round-off (|W| h^-1 eps ~ 1e-6 Pa).
      const double dW = (evaluate(plus, unused) - evaluate(minus, unused)) / (2 * h);
      worst = std::max(worst, std::abs(dW - P(i, j)) / sigma0.norm());
    }
  INFO("worst |dW/dF - P| / |sigma_0| = " << worst);
  CHECK(worst < 1e-8);
  Mat3 at_rest;
  evaluate(Mat3::Identity(), at_rest);
  CHECK((at_rest - sigma0).norm() < 1e-12 * sigma0.norm());
}

TEST_CASE("a geostatic stress under a sloping ground in 3D: the section's H(x), z up, the same for every y") {
  // A slope section (plateau 4 m high to x = 10, 45 deg down to x = 14) extruded 1.5 m
  // along y. Each point must hold, at F = 1, sigma_zz = -rho g (H(x) - z) with the
  // ground H(x) of the surface pairs, and sigma_xx = sigma_yy = K0 sigma_zz (dry).
  const std::string initial =
      "<initial_stress type=\"geostatic\" surface=\"0 4; 10 4; 14 0\" K0=\"0.5\" gravity=\"9.81\"/>\n";
  testing::Environment env;
  std::string xml = testing::block_scene(3, {{"spacing", "0.5"}, {"upper", "1 1 1"}}, initial);
  xml.replace(xml.find("<box lower=\"0 0 0\" upper=\"1 1 1\"/>"), 34,
              "<extrusion from=\"0\" to=\"1.5\"><polygon points=\"0 0  14 0  10 4  0 4\"/></extrusion>");
  Scene scene = env.build(xml);
  Model& m = scene.simulation->model;
  m.compute_internal_force(0.0);
  double worst = 0, deepest = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
    const double ground = X.x() <= 10 ? 4.0 : 4.0 - (X.x() - 10);
    const double sigma_v = -1000 * 9.81 * std::max(0.0, ground - X.z());
    const Mat3 expected = Vec3(0.5 * sigma_v, 0.5 * sigma_v, sigma_v).asDiagonal();
    worst = std::max(worst, (m.piola_stress[i] - expected).norm());
    deepest = std::min(deepest, sigma_v);
  }
  // Three layers of the 2D section's cells.
  std::string section = testing::block_scene(2, {{"spacing", "0.5"}, {"upper", "1 1"}});
  section.replace(section.find("<box lower=\"0 0\" upper=\"1 1\"/>"), 30, "<polygon points=\"0 0  14 0  10 4  0 4\"/>");
  CHECK(m.point_count() == 3 * env.build(section).simulation->model.point_count());
  CHECK(deepest < -3.5 * 1000 * 9.81);
  CHECK(worst < 1e-9 * std::abs(deepest));
}
