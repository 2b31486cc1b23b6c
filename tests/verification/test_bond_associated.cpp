// The bond-associated formulation (docs/theory.md 3) against exact properties of its
// discrete energy W = sum_q c_q psi(F_q): affine motions give every bond the imposed F
// and no interior force, the force is -dW/du, total force and moment vanish, the
// stiffness has no null space beyond the rigid motions (the point formulation without
// its penalty has), and a yielded, prestressed block spun through 360 degrees carries
// its stress round with it.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/interfaces/integrator.hpp"
#include "periporo/constitutive/hencky.hpp"
#include "periporo/mechanics/shape_tensor.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/re_reference.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

const char* const kBond = "type=\"bond_associated\"";
const char* const kBondPoints = "type=\"bond_associated\" volume=\"points\"";
const char* const kBondConsistent = "type=\"bond_associated\" weights=\"consistent\"";
const char* const kBondLens = "type=\"bond_associated\" gradient=\"sub_family\"";
const char* const kBondYielding = "type=\"bond_associated\" volume=\"yielding\"";

Mat3 rotation(int D, double theta) {
  return Eigen::AngleAxisd(theta, Vec3(0, 0, 1)).toRotationMatrix() *
         (D == 3 ? Eigen::AngleAxisd(0.5 * theta, Vec3(1, 0, 0)).toRotationMatrix() : Mat3::Identity());
}

// Stretch 30 %, a shear, then a rotation of 90 degrees (about z; in 3D also 45 about x).
Mat3 large_affine_map(int D) {
  Mat3 U = Mat3::Identity();
  U.topLeftCorner(D, D).diagonal().setConstant(0.9);
  U(0, 0) = 1.3;
  U(0, 1) = 0.2;
  if (D == 3) U(1, 2) = -0.1;
  return rotation(D, 0.5 * std::numbers::pi) * U;
}

void place(Model& m, const std::function<Vec3(const Vec3&)>& motion) {
  for (Size i = 0; i < m.point_count(); ++i) {
    const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
    const Vec3 x = motion(X);
    for (int d = 0; d < m.dimension; ++d) m.displacement[m.dimension * i + d] = x[d] - X[d];
  }
  m.update_positions();
}

// Integration points of the (single) Drucker-Prager material that flowed in the last step
// (its documented state layout: b^e 6, zeta, ln J^p, then the yield flag).
double yielded_bonds(const Model& m) {
  const auto& mat = m.materials[0];
  double yielded = 0;
  for (Size q = 0; q < mat.integration_points.size(); ++q) yielded += mat.state[q * mat.state_stride + 8];
  return yielded;
}

double largest_bond_stress(const Model& m) {
  double s = 0;
  for (const Mat3& P : m.bond_integration.piola_stress) s = std::max(s, P.norm());
  return s;
}

}  // namespace

TEST_CASE("bond-associated: an affine motion gives every bond the imposed F, and no interior force") {
  for (int D : {2, 3}) {
    for (const char* formulation : {kBond, kBondPoints, kBondConsistent, kBondLens}) {
      for (const char* jitter : {"0", "0.3"}) {
        const double size = D == 2 ? 2.4 : 1.6;
        testing::Environment env;
        Scene scene = env.build(testing::block_scene(
            D, {{"correspondence", formulation}, {"jitter", jitter}, {"ratio", D == 2 ? "3.015" : "2.015"},
                {"upper", D == 2 ? "2.4 2.4" : "1.6 1.6 1.6"}}));
        Model& m = scene.simulation->model;
        const Mat3 F0 = large_affine_map(D);
        place(m, [&](const Vec3& X) { return Vec3(F0 * X + Vec3(0.3, -0.2, 0.1)); });
        m.compute_internal_force(0.0);
        double F_error = 0;
        for (const Mat3& F : m.bond_integration.deformation_gradient) F_error = std::max(F_error, (F - F0).norm());
        const double P = largest_bond_stress(m);
        REQUIRE(P > 1e5);  // really stressed
        // The bond force reaches three horizons: a pair's weight holds both ends' n.
        const double margin = 3 * m.horizon + 0.5 * m.spacing;
        double worst = 0;
        Size interior = 0;
        for (Size i = 0; i < m.point_count(); ++i) {
          if (!testing::is_interior(m, static_cast<Index>(i), margin, Vec3::Zero(), Vec3::Constant(size))) continue;
          ++interior;
          worst = std::max(worst, m.point_vector(m.force_density, static_cast<Index>(i)).norm() * m.horizon / P);
        }
        INFO("D=" << D << " " << formulation << " jitter=" << jitter << ": |F_b - F| " << F_error
                  << ", interior |L| delta / |P| " << worst << " over " << interior << " points");
        CHECK(F_error < 1e-12 * F0.norm());
        // Every bond carries the same stress, so the point averages (theory 3.5) are it too.
        double P_error = 0;
        for (const Mat3& Pi : m.piola_stress)
          P_error = std::max(P_error, (Pi - m.bond_integration.piola_stress.front()).norm());
        CHECK(P_error < 1e-12 * P);
        CHECK(interior > 0);
        // On a jittered lattice the shares are not linearly consistent (docs/verification.md,
        // bond-associated: 0.5 at jitter 0.3, the point formulation 0.2); the consistent
        // weights are (theory 3.7), through the force kernel that never saw them computed.
        const bool consistent = std::string(formulation).find("consistent") != std::string::npos;
        if (std::string(jitter) == "0" || consistent) CHECK(worst < 1e-10);
        if (std::string(jitter) != "0" && !consistent) CHECK(worst > 0.1);  // the miss is real
      }
    }
  }
}

namespace {

// A random smooth-plus-rough deformation: an affine part and a random 2 % of dx per dof.
void deform_randomly(Model& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Mat3 A = Mat3::Identity();
  A.topLeftCorner(m.dimension, m.dimension) += 0.05 * Mat3::Random().topLeftCorner(m.dimension, m.dimension);
  place(m, [&](const Vec3& X) {
    Vec3 r(u(rng), u(rng), u(rng));
    return Vec3(A * X + 0.02 * m.spacing * r);
  });
}

double energy_at(Model& m) {
  m.compute_internal_force(0.0);
  return m.stored_energy();
}

// The force L V against central differences of W over a sample of degrees of freedom
// (every 7th), at the model's current displacement: {largest |L V + dW/du|, largest |L V|}.
std::pair<double, double> force_against_energy(Model& m) {
  m.compute_internal_force(0.0);
  const std::vector<double> L = m.force_density;
  const double h = 1e-6 * m.spacing;
  double worst = 0, scale = 0;
  for (Size k = 0; k < L.size(); k += 7) {
    const double x0 = m.displacement[k];
    m.displacement[k] = x0 + h;
    m.update_positions();
    const double up = energy_at(m);
    m.displacement[k] = x0 - h;
    m.update_positions();
    const double down = energy_at(m);
    m.displacement[k] = x0;
    m.update_positions();
    const double exact = L[k] * m.volume[k / static_cast<Size>(m.dimension)];
    worst = std::max(worst, std::abs(exact + (up - down) / (2 * h)));
    scale = std::max(scale, std::abs(exact));
  }
  return {worst, scale};
}

}  // namespace

TEST_CASE("bond-associated: the force is -dW/du, and total force and moment vanish") {
  for (int D : {2, 3}) {
    for (const char* formulation : {kBond, kBondPoints, kBondConsistent, kBondLens}) {
      testing::Environment env;
      Scene scene = env.build(testing::block_scene(
          D, {{"correspondence", formulation}, {"jitter", "0.3"}, {"influence", "conical"},
              {"upper", D == 2 ? "0.8 0.6" : "0.5 0.4 0.4"}}));
      Model& m = scene.simulation->model;
      deform_randomly(m, 7);
      m.compute_internal_force(0.0);
      const std::vector<double> L = m.force_density;
      const auto [worst, scale] = force_against_energy(m);
      // Total force and moment of the internal forces (a free body in any state).
      Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
      double magnitude = 0, arm = 0;
      for (Size i = 0; i < m.point_count(); ++i) {
        const Vec3 f = m.point_vector(L, static_cast<Index>(i)) * m.volume[i];
        const Vec3 x = m.point_vector(m.position, static_cast<Index>(i));
        force += f;
        moment += x.cross(f);
        magnitude += f.norm();
        arm = std::max(arm, x.norm());
      }
      INFO("D=" << D << " " << formulation << ": |L V + dW/du| " << worst << " of " << scale << "; total force "
                << force.norm() << ", moment " << moment.norm() << " against sum |f| " << magnitude);
      REQUIRE(scale > 0);
      CHECK(worst < 1e-6 * scale);
      CHECK(force.norm() < 1e-12 * magnitude);
      CHECK(moment.norm() < 1e-12 * magnitude * arm);
    }
  }
}

namespace {

// Eigenvalues of the stiffness -d(L V)/du of a free patch at the reference state
// (central differences of the force), divided by the shear modulus (2D: Pa / Pa).
Eigen::VectorXd patch_stiffness_eigenvalues(Model& m) {
  const Size n = m.displacement.size();
  Eigen::MatrixXd K(n, n);
  const double h = 1e-7 * m.spacing;
  for (Size b = 0; b < n; ++b) {
    std::vector<double> column(n);
    for (double sign : {1.0, -1.0}) {
      m.displacement[b] = sign * h;
      m.update_positions();
      m.compute_internal_force(0.0);
      for (Size a = 0; a < n; ++a)
        column[a] -= sign * m.force_density[a] * m.volume[a / static_cast<Size>(m.dimension)] / (2 * h);
    }
    m.displacement[b] = 0;
    for (Size a = 0; a < n; ++a) K(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = column[a];
  }
  m.update_positions();
  const Eigen::MatrixXd symmetric = 0.5 * (K + K.transpose());
  CHECK((K - K.transpose()).norm() < 1e-5 * K.norm());  // the force has an energy
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric).eigenvalues() / m.materials[0].moduli.shear;
}

}  // namespace

TEST_CASE("bond-associated: a free patch has no zero-energy modes, and the point formulation without penalty has") {
  // 8 x 8 points, delta = 3.015 dx, constant influence: 3 rigid modes in plane strain.
  const auto lowest = [](const std::map<std::string, std::string>& v) {
    std::map<std::string, std::string> values = {{"upper", "0.8 0.8"}, {"shear", "1e6"}, {"bulk", "2.1667e6"}};
    for (const auto& [key, value] : v) values[key] = value;
    testing::Environment env;
    Scene scene = env.build(testing::block_scene(2, values));
    return patch_stiffness_eigenvalues(scene.simulation->model);
  };
  const Eigen::VectorXd bond = lowest({{"correspondence", kBond}});
  const Eigen::VectorXd points = lowest({{"correspondence", kBondPoints}});
  const Eigen::VectorXd lens = lowest({{"correspondence", kBondLens}});

  // Consistent weights (theory 3.7) on a jittered patch large enough to have interior
  // points (24 x 24), against the shares on the same points: still no soft mode.
  const std::map<std::string, std::string> jittered = {{"upper", "2.4 2.4"}, {"jitter", "0.3"}};
  auto with = [&](const char* formulation) {
    auto v = jittered;
    v["correspondence"] = formulation;
    return v;
  };
  const Eigen::VectorXd consistent = lowest(with(kBondConsistent));
  const Eigen::VectorXd shares = lowest(with(kBond));
  const Eigen::VectorXd penalty = lowest({{"stabilization", "0.5"}});
  const Eigen::VectorXd bare = lowest({{"stabilization", "0"}});
  const auto below = [](const Eigen::VectorXd& e, double limit) { return (e.array() < limit).count(); };
  INFO("lowest non-rigid eigenvalue / mu: bond " << bond(3) << ", bond with point volume " << points(3)
       << ", point C_s 0.5 " << penalty(3) << ", point C_s 0 " << bare(3) << " (" << below(bare, 0.02)
       << " below 0.02); jittered 24 x 24: consistent weights " << consistent(3) << ", shares " << shares(3)
       << "; sub-family gradient " << lens(3));
  // Three rigid modes in every formulation (translations and the infinitesimal rotation).
  for (const auto* e : {&bond, &points, &lens, &consistent, &shares, &penalty, &bare}) CHECK(std::abs((*e)(2)) < 1e-6 * (*e)(e->size() - 1));
  // Above them, a formulation without spurious modes starts at the patch's lowest
  // physical mode, at the same order in every consistent formulation (0.34 mu with the
  // penalty); a zero-energy mode lies orders below it (the bare point formulation: 7e-4 mu,
  // and 21 modes below 0.02 mu; prototype of docs/theory.md 3: 0.25 mu for the bond form).
  CHECK(bond(3) > 0.5 * penalty(3));
  CHECK(points(3) > 0.5 * penalty(3));
  CHECK(lens(3) > 0.5 * penalty(3));
  CHECK(below(lens, 0.02) == 3);
  CHECK(consistent(3) > 0.5 * shares(3));
  CHECK(below(bond, 0.02) == 3);
  CHECK(below(consistent, 0.5 * shares(3)) == 3);
  CHECK(below(bare, 0.02) > 3);
  CHECK(bare(3) < 0.01 * penalty(3));
}

namespace {

const char* const kYieldingSoil =
    "cohesion=\"2e4\" residual_cohesion=\"8e3\" softening_modulus=\"-2e5\" friction_angle=\"35\" "
    "dilation_angle=\"15\" matching=\"plane_strain_non_associated\"";

// Kirchhoff stress of every integration point.
std::vector<Mat3> bond_kirchhoff(const Model& m) {
  std::vector<Mat3> tau;
  for (Size q = 0; q < m.bond_integration.size(); ++q)
    tau.push_back(m.bond_integration.piola_stress[q] * m.bond_integration.deformation_gradient[q].transpose());
  return tau;
}

}  // namespace

TEST_CASE("bond-associated: a yielded, prestressed block spun through 360 degrees keeps its stress objective") {
  for (int D : {2, 3}) {
    for (const char* formulation : {kBond, kBondPoints, kBondLens, kBondYielding}) {
      testing::Environment env;
      Scene scene = env.build(testing::block_scene(
          D, {{"correspondence", formulation}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
              {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", kYieldingSoil},
              {"upper", D == 2 ? "0.6 0.6" : "0.4 0.4 0.4"}}));
      Model& m = scene.simulation->model;
      // Compress and shear into the plastic range in 40 steps.
      Mat3 G = Mat3::Identity();
      for (int n = 1; n <= 40; ++n) {
        G = Mat3::Identity();
        G(0, 0) = 1 - 0.0015 * n;
        G(0, 1) = 0.001 * n;
        place(m, [&](const Vec3& X) { return Vec3(G * X); });
        m.compute_internal_force(1e-3);
      }
      REQUIRE(yielded_bonds(m) == static_cast<double>(m.bond_integration.size()));  // every bond flows
      // Material outputs per point are family averages of identical bond values (theory 3.5).
      std::vector<double> local(m.materials[0].integration_points.size()), averaged(m.point_count(), 0.0);
      m.materials[0].model->evaluate_output(m.material_batch(0), 0, local.data());
      m.material_output(0, 0, averaged);
      REQUIRE(local.front() > 1e-3);  // a plastic strain, not zero
      for (double v : averaged) CHECK(std::abs(v - local.front()) < 1e-12 * local.front());
      const std::vector<Mat3> tau0 = bond_kirchhoff(m);
      double worst = 0, size = 0;
      for (const Mat3& t : tau0) size = std::max(size, t.norm());
      const int steps = 72;
      for (int n = 1; n <= steps; ++n) {
        const Mat3 R = rotation(D, 2 * std::numbers::pi * n / steps);
        place(m, [&](const Vec3& X) { return Vec3(R * G * X); });
        m.compute_internal_force(1e-3);
        const std::vector<Mat3> tau = bond_kirchhoff(m);
        for (Size q = 0; q < tau.size(); ++q) worst = std::max(worst, (tau[q] - R * tau0[q] * R.transpose()).norm());
      }
      INFO("D=" << D << " " << formulation << ": |tau - R tau0 R^T| " << worst << " of |tau0| " << size);
      CHECK(size > 1e4);
      CHECK(worst < 1e-9 * size);
    }
  }
}

TEST_CASE("bond-associated: a restart from a checkpoint continues bit for bit, bond states included") {
  const std::string loading =
      "<regions><region name=\"top\"><box lower=\"-1 0.5\" upper=\"2 1\"/></region>"
      "<region name=\"bottom\"><box lower=\"-1 -1\" upper=\"2 0.1\"/></region></regions>\n"
      "<boundary_conditions>"
      "<boundary type=\"prescribed_velocity\" region=\"top\" component=\"y\" value=\"-0.5\"/>"
      "<boundary type=\"prescribed_displacement\" region=\"bottom\" component=\"y\" value=\"0\"/>"
      "<boundary type=\"prescribed_displacement\" region=\"bottom\" component=\"x\" value=\"0\"/>"
      "</boundary_conditions>\n";
  // The selective variant, and consistent weights on a jittered lattice (their factors
  // are part of the checkpoint).
  for (const auto& [formulation, jitter, spacing] :
       {std::tuple{kBondPoints, "0", "0.05"}, std::tuple{kBondConsistent, "0.3", "0.03"},
        std::tuple{kBondLens, "0.3", "0.05"}, std::tuple{kBondYielding, "0", "0.05"}}) {
  INFO(formulation);
  const std::string xml = testing::block_scene(
      2, {{"correspondence", formulation}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
          {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", kYieldingSoil}, {"spacing", spacing},
          {"upper", "1 0.6"}, {"jitter", jitter}},
      loading);
  testing::Environment env;
  Scene first = env.build(xml);
  Model& m = first.simulation->model;
  const double dt = first.simulation->time_step;
  first.simulation->integrator->initialize(m);
  for (int n = 0; n < 200; ++n) first.simulation->integrator->step(m, dt);
  REQUIRE(yielded_bonds(m) > 0);  // plastic bond states are part of what is restored
  const auto& factor = m.bond_integration.pair_factor;  // consistent weights: really corrected
  if (formulation == kBondConsistent)
    REQUIRE(std::any_of(factor.begin(), factor.end(), [](double f) { return std::abs(f - 1) > 0.1; }));
  const TemporaryDirectory scratch("periporo_bond_associated");
  write_checkpoint(*first.simulation, xml, scratch.path() / "checkpoint.h5");
  Scene second = env.build(xml);
  Model& r = second.simulation->model;
  restore_checkpoint(*second.simulation, scratch.path() / "checkpoint.h5");
  for (int n = 0; n < 20; ++n) {
    first.simulation->integrator->step(m, dt);
    second.simulation->integrator->step(r, dt);
  }
  CHECK(r.displacement == m.displacement);
  CHECK(r.velocity == m.velocity);
  CHECK(r.materials[0].state == m.materials[0].state);
  CHECK(r.bond_integration.piola_stress == m.bond_integration.piola_stress);
  CHECK(r.bond_integration.weight == m.bond_integration.weight);
  }
}

namespace {

// The Drucker-Prager state layout (materials/drucker_prager): b^e 6, then zeta.
constexpr Size kZeta = 6;

// A Drucker-Prager block that stays elastic (c0 = 1e12 Pa) but whose integration points
// carry zeta = factor(q) zeta_y, so the yielding indicator min(1, zeta / zeta_y) is factor(q).
Scene elastic_block_with_indicator(testing::Environment& env, int D, const char* formulation,
                                   const std::function<double(Size)>& factor) {
  Scene scene = env.build(testing::block_scene(
      D, {{"correspondence", formulation}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
          {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", "cohesion=\"1e12\" friction_angle=\"0\" dilation_angle=\"0\" matching=\"plane_strain_associated\""}, {"jitter", "0.3"},
          {"influence", "conical"}, {"upper", D == 2 ? "0.8 0.6" : "0.5 0.4 0.4"}}));
  auto& mat = scene.simulation->model.materials[0];
  const double zeta_y = 1e12 / 2.2e6;
  for (Size q = 0; q < mat.integration_points.size(); ++q) mat.state[q * mat.state_stride + kZeta] = factor(q) * zeta_y;
  return scene;
}

}  // namespace

TEST_CASE("bond-associated, volume from the ends where the bond yields: the force is -dW/du for any share, "
          "and its limits are the bond's volume and the points' volume") {
  for (int D : {2, 3}) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1.5);  // a third of the bonds flow fully (share 1)
    std::vector<double> factors(100000);
    for (double& f : factors) f = u(rng);
    testing::Environment env;
    Scene scene = elastic_block_with_indicator(env, D, kBondYielding, [&](Size q) { return factors[q]; });
    Model& m = scene.simulation->model;
    deform_randomly(m, 7);
    m.compute_internal_force(0.0);
    const auto& shares = m.bond_integration.volume_share;
    REQUIRE(std::count(shares.begin(), shares.end(), 1.0) > 0);
    REQUIRE(std::count_if(shares.begin(), shares.end(), [](double a) { return a > 0.05 && a < 0.95; }) > 0);
    const auto [worst, scale] = force_against_energy(m);
    INFO("D=" << D << ": |L V + dW/du| " << worst << " of " << scale);
    REQUIRE(scale > 0);
    CHECK(worst < 1e-6 * scale);

    // Share 0 everywhere (elastic) is volume="bond", share 1 (flowing) is volume="points".
    for (const auto& [share, limit] : {std::pair{0.0, kBond}, std::pair{1.0, kBondPoints}}) {
      const auto force_of = [&](const char* formulation) {
        testing::Environment e;
        Scene s = elastic_block_with_indicator(e, D, formulation, [&](Size) { return share == 0.0 ? 0.0 : 2.0; });
        s.simulation->model.displacement = m.displacement;  // the same random deformation
        s.simulation->model.update_positions();
        s.simulation->model.compute_internal_force(0.0);
        return s.simulation->model.force_density;
      };
      const std::vector<double> yielding = force_of(kBondYielding), reference = force_of(limit);
      double difference = 0, size = 0;
      for (Size k = 0; k < yielding.size(); ++k) {
        difference = std::max(difference, std::abs(yielding[k] - reference[k]));
        size = std::max(size, std::abs(reference[k]));
      }
      INFO("D=" << D << ", share " << share << ": |L - L(" << limit << ")| " << difference << " of " << size);
      CHECK(difference <= 1e-12 * size);
    }
  }
}

namespace {

// Bond failure on (at a stretch never reached) and every bond across the plane x = cut
// broken by hand, then the random deformation of deform_randomly(m, 7).
void cut_by_hand(Model& m, double cut) {
  m.bond_failure.critical_stretch = 1e6;
  const Size D = static_cast<Size>(m.dimension);
  const auto side = [&](Size i) { return m.reference_position[D * i] < cut; };
  for (Size i = 0; i < m.point_count(); ++i)
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b)
      if (side(i) != side(static_cast<Size>(m.bonds.neighbor[b]))) m.bonds.weight[b] = 0.0;
  std::vector<Size> singular;
  compute_shape_tensors(m, singular);
  REQUIRE(singular.empty());
  m.formulation->bonds_changed(m);
  deform_randomly(m, 7);
}

}  // namespace

TEST_CASE("bond-associated, volume from the ends with bond failure: a pair takes it only as far as its ends' "
          "families are intact, and the force stays -dW/du") {
  // Every bond across the plane x = cut broken by hand (bond failure on, at a stretch never
  // reached): a pair's share must be its material's (the yielding indicator, or 1 for the
  // points' volume) times 1 - max(d_i, d_j), with d the share of each end's family volume
  // across the cut, counted here from the reference positions (theory 3.3a). And the
  // points' volume with that factor is volume="yielding" where every bond flows.
  for (int D : {2, 3})
    for (const char* formulation : {kBondYielding, kBondPoints}) {
      INFO("D=" << D << ", " << formulation);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> u(0, 1.5);
      std::vector<double> factors(100000);
      for (double& f : factors) f = u(rng);
      testing::Environment env;
      Scene scene = elastic_block_with_indicator(env, D, formulation, [&](Size q) { return factors[q]; });
      Model& m = scene.simulation->model;
      const double cut = D == 2 ? 0.41 : 0.26;
      const auto side = [&](Size i) { return m.reference_position[static_cast<Size>(D) * i] < cut; };
      cut_by_hand(m, cut);
      std::vector<double> indicator;  // the state the shares are taken from
      m.integration_point_yielding(indicator);
      m.compute_internal_force(0.0);
      const auto intact = [&](Size i) {
        double across = 0, family = 0;
        for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
          const Size j = static_cast<Size>(m.bonds.neighbor[b]);
          family += m.volume[j];
          if (side(i) != side(j)) across += m.volume[j];
        }
        return 1.0 - across / family;
      };
      const auto& b = m.bond_integration;
      REQUIRE(b.volume_share.size() == b.pair_count());
      double worst = 0;
      Size reduced = 0;
      for (Size p = 0; p < b.pair_count(); ++p) {
        if (side(b.first[p]) != side(b.second[p])) continue;  // broken: it carries nothing
        double material = formulation == kBondPoints ? 1.0 : 0.0;
        for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q) material = std::max(material, indicator[q]);
        const double factor = std::min(intact(b.first[p]), intact(b.second[p]));
        worst = std::max(worst, std::abs(b.volume_share[p] - material * factor));
        if (factor < 0.9 && material > 0.5) ++reduced;
      }
      INFO(reduced << " pairs near the cut take less than 0.9 of their share; worst share error " << worst);
      CHECK(reduced > 10);
      CHECK(worst < 1e-14);
      const auto [error, scale] = force_against_energy(m);
      INFO("|L V + dW/du| " << error << " of " << scale);
      REQUIRE(scale > 0);
      CHECK(error < 1e-6 * scale);
    }
  // The points' volume takes the same factor: it is volume="yielding" where everything flows.
  for (int D : {2, 3}) {
    std::vector<double> displacement;  // the first one's random deformation, for both
    const auto force_of = [&](const char* formulation) {
      testing::Environment env;
      Scene s = elastic_block_with_indicator(env, D, formulation, [](Size) { return 2.0; });
      Model& m = s.simulation->model;
      cut_by_hand(m, D == 2 ? 0.41 : 0.26);
      if (displacement.empty()) displacement = m.displacement;
      m.displacement = displacement;
      m.update_positions();
      m.compute_internal_force(0.0);
      return m.force_density;
    };
    const std::vector<double> points = force_of(kBondPoints), flowing = force_of(kBondYielding);
    double difference = 0, size = 0;
    for (Size k = 0; k < points.size(); ++k) {
      difference = std::max(difference, std::abs(points[k] - flowing[k]));
      size = std::max(size, std::abs(flowing[k]));
    }
    INFO("D=" << D << ": |L(points) - L(yielding, all flowing)| " << difference << " of " << size);
    REQUIRE(size > 0);
    CHECK(difference <= 1e-12 * size);
  }
}

TEST_CASE("bond-associated, volume from the ends where the bond yields: an isochoric band narrower than the "
          "horizon leaves a Tresca clay's flowing bonds without pressure, and with the bond's own volume it locks") {
  // Plane strain, nu = 0.495 (K = 100 G), phi = psi = 0: a simple shear u_x = s(y) confined
  // to one row of bonds (0.45 < y < 0.5) is isochoric, so the exact pressure is zero. The
  // interior points' gradients are I + e_x (x) v with v_x = 0 (their families are symmetric
  // in x), so det Fbar = 1 and a bond that flows (share 1) takes J* = 1: no pressure. With
  // the bond's own volume the rank-one correction gives the crossing bonds a volume change
  // that K turns into a pressure far above the strength (theory 3.3).
  const auto pressures = [](const char* formulation, double& flowing_worst, Size& flowing, double& worst) {
    testing::Environment env;
    Scene scene = env.build(testing::block_scene(
        2, {{"correspondence", formulation}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
            {"bulk", "2.2e8"}, {"shear", "2.2e6"}, {"material_extra", "cohesion=\"2e4\" friction_angle=\"0\" dilation_angle=\"0\" matching=\"plane_strain_associated\""}, {"spacing", "0.05"},
            {"upper", "1 1"}}));
    Model& m = scene.simulation->model;
    for (int n = 1; n <= 40; ++n) {
      const double offset = 0.1 * m.spacing * n / 40;  // a shear strain of 0.1 in the band
      place(m, [&](const Vec3& X) { return Vec3(X.x() + offset * std::clamp((X.y() - 0.45) / 0.05, 0.0, 1.0), X.y(), 0); });
      m.compute_internal_force(1e-3);
    }
    const auto& b = m.bond_integration;
    flowing_worst = worst = 0;
    flowing = 0;
    for (Size q = 0; q < b.size(); ++q) {
      const Size p = b.pair[q];
      const double x1 = m.reference_position[2 * b.first[p]], x2 = m.reference_position[2 * b.second[p]];
      if (std::min(x1, x2) < 1.5 * m.horizon || std::max(x1, x2) > 1 - 1.5 * m.horizon) continue;  // sides
      const double pressure = std::abs((b.piola_stress[q] * b.deformation_gradient[q].transpose()).trace() / 3);
      worst = std::max(worst, pressure);
      if (!b.volume_share.empty() && b.volume_share[p] == 1.0) {
        flowing_worst = std::max(flowing_worst, pressure);
        ++flowing;
      }
    }
  };
  double flowing_worst = 0, worst = 0, bond_flowing_worst = 0, bond_worst = 0;
  Size flowing = 0, bond_flowing = 0;
  pressures(kBondYielding, flowing_worst, flowing, worst);
  pressures(kBond, bond_flowing_worst, bond_flowing, bond_worst);
  INFO(flowing << " interior bonds flow fully: largest |p| " << flowing_worst << " Pa (all interior bonds: " << worst
               << "); with the bond's volume the largest |p| is " << bond_worst << " Pa; c0 = 2e4 Pa");
  REQUIRE(flowing > 100);
  CHECK(flowing_worst < 1e-6 * 2e4);
  CHECK(bond_worst > 10 * 2e4);  // the locking the variant removes is real
}

TEST_CASE("bond-associated: a geostatic initial stress is set on every bond at its midpoint") {
  // Sloping ground (H from 1.2 to 0.8 m across the block) so that the stress varies in
  // both directions; K0 = 0.6, rho = 1000, g = 9.81. In the in-situ reference F = 1, so
  // each bond's Kirchhoff stress must be the field at the bond's midpoint (theory 6.4).
  const std::string xml = testing::block_scene(
      2, {{"correspondence", kBond}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
          {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", kYieldingSoil}, {"upper", "1 0.8"}},
      "<initial_stress type=\"geostatic\" surface=\"0 1.2; 1 0.8\" K0=\"0.6\"/>\n");
  testing::Environment env;
  Scene scene = env.build(xml);
  Model& m = scene.simulation->model;
  m.compute_internal_force(0.0);
  const auto& b = m.bond_integration;
  double worst = 0, largest = 0;
  for (Size q = 0; q < b.size(); ++q) {
    const Size p = b.pair[q];
    const Vec3 X = 0.5 * (m.point_vector(m.reference_position, b.first[p]) +
                          m.point_vector(m.reference_position, b.second[p]));
    const double depth = std::max(0.0, 1.2 - 0.4 * X.x() - X.y());
    Mat3 expected = Mat3::Identity() * (-0.6 * 1000 * 9.81 * depth);
    expected(1, 1) = -1000 * 9.81 * depth;
    const Mat3 tau = b.piola_stress[q] * b.deformation_gradient[q].transpose();
    worst = std::max(worst, (tau - expected).norm());
    largest = std::max(largest, expected.norm());
  }
  INFO("largest |tau0| " << largest << ", worst |tau - tau0(midpoint)| " << worst);
  REQUIRE(largest > 1e3);
  CHECK(worst < 1e-9 * largest);
}

TEST_CASE("bond-associated: two materials share their bonds, and the energy of an affine motion is exact") {
  // Left half soft, right half stiff (Hencky, K and mu differing by 4x): for a uniform F
  // the energy must be sum_i V_i psi_m(i)(F) exactly (theory 3.2, 3.4), with psi of each
  // material from its principal log strains. Both bond gradients (theory 3.1, 3.8).
  for (const char* formulation : {kBond, kBondLens}) {
  INFO(formulation);
  const std::string xml = testing::two_material_scene("  <correspondence " + std::string(formulation) + "/>\n");
  testing::Environment env;
  Scene scene = env.build(xml);
  Model& m = scene.simulation->model;
  const auto& b = m.bond_integration;
  Size mixed = 0;
  for (Size p = 0; p < b.pair_count(); ++p) mixed += b.ip_offset[p + 1] - b.ip_offset[p] == 2 ? 1 : 0;
  REQUIRE(mixed > 0);  // bonds across the interface carry one integration point per material
  const double stretch_x = 1.2, stretch_y = 0.9;
  place(m, [&](const Vec3& X) { return Vec3(stretch_x * X.x(), stretch_y * X.y(), 0); });
  const Vec3 eps(std::log(stretch_x), std::log(stretch_y), 0);
  double exact = 0;
  for (Size i = 0; i < m.point_count(); ++i)
    exact += m.volume[i] * hencky::energy(eps, m.materials[static_cast<Size>(m.material_of[i])].moduli);
  const double energy = energy_at(m);
  INFO("energy " << energy << " against " << exact << " (" << mixed << " mixed bonds)");
  CHECK(std::abs(energy - exact) < 1e-12 * exact);
  }
}

TEST_CASE("bond-associated: <stabilization> is refused, naming the element") {
  testing::Environment env;
  const std::string xml = testing::block_scene(2, {{"correspondence", kBond}});
  const auto at = xml.find("<correspondence");
  const std::string both = xml.substr(0, at) + "<stabilization coefficient=\"0.5\"/>\n  " + xml.substr(at);
  REQUIRE_THROWS_WITH(env.build(both), Catch::Contains("<stabilization>") &&
                                           Catch::Contains("applies to the point formulation only"));
}

TEST_CASE("bond-associated: re-referencing a yielded block keeps every bond's stress and resets its F") {
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(
      2, {{"correspondence", kBondPoints}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
          {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", kYieldingSoil}, {"upper", "0.6 0.6"}}));
  Model& m = scene.simulation->model;
  for (int n = 1; n <= 40; ++n) {
    Mat3 G = Mat3::Identity();
    G(0, 0) = 1 - 0.0015 * n;
    G(0, 1) = 0.001 * n;
    place(m, [&](const Vec3& X) { return Vec3(G * X); });
    m.compute_internal_force(1e-3);
  }
  REQUIRE(yielded_bonds(m) > 0);
  const std::vector<Mat3> before = bond_kirchhoff(m);
  re_reference(m);
  double F_error = 0, tau_error = 0, size = 0;
  for (const Mat3& F : m.bond_integration.deformation_gradient) F_error = std::max(F_error, (F - Mat3::Identity()).norm());
  const std::vector<Mat3> after = bond_kirchhoff(m);
  for (Size q = 0; q < after.size(); ++q) {
    tau_error = std::max(tau_error, (after[q] - before[q]).norm());
    size = std::max(size, before[q].norm());
  }
  CHECK(F_error == 0);
  CHECK(tau_error < 1e-9 * size);
}

TEST_CASE("bond-associated: a bond turned inside out stops the run, naming the bond, while every point F is fine") {
  // Point j shifted by 2 dx along x: its own F stays 1 (a uniform shift of its family), its
  // neighbours' F change by one bond's share, but its bond to the nearest neighbour at
  // xi = (-dx, 0) gets F_b = Fbar + (2 dx e_x) (x) xi / dx^2, det F_b ~ 1 - 2 < 0.
  for (const char* formulation : {kBond, kBondPoints, kBondLens}) {
    testing::Environment env;
    Scene scene = env.build(testing::block_scene(2, {{"correspondence", formulation}, {"upper", "1 1"}}));
    Model& m = scene.simulation->model;
    Index j = 0;
    double best = 1e300;
    for (Size i = 0; i < m.point_count(); ++i) {  // the point nearest the centre
      const double d = std::hypot(m.reference_position[2 * i] - 0.5, m.reference_position[2 * i + 1] - 0.5);
      if (d < best) best = d, j = static_cast<Index>(i);
    }
    m.displacement[2 * static_cast<Size>(j)] = 2 * m.spacing;
    m.update_positions();
    INFO(formulation);
    try {
      m.compute_internal_force(1e-3);
      FAIL("no error for an inverted bond");
    } catch (const RunError& e) {
      CHECK_THAT(e.what(), Catch::Contains("the bond between points") && Catch::Contains("J = det F_b = -") &&
                               Catch::Contains("must be positive and finite"));
    }
    for (Size i = 0; i < m.point_count(); ++i) CHECK(m.deformation_gradient[i].determinant() > 0.5);
  }
}

TEST_CASE("bond-associated: an initial stress on part of the body stresses the bonds with both ends in it") {
  // Level ground at 1.0 over the region y < 0.4 only: a bond gets the field at its
  // midpoint when both its ends lie in the region (theory 6.4), none otherwise.
  const std::string xml = testing::block_scene(
      2, {{"correspondence", kBond}, {"plugin", "drucker_prager"}, {"material", "drucker_prager"},
          {"bulk", "3.8e6"}, {"shear", "2.2e6"}, {"material_extra", kYieldingSoil}, {"upper", "1 0.8"}},
      "<regions><region name=\"lower\"><box lower=\"-1 -1\" upper=\"2 0.4\"/></region></regions>\n"
      "<initial_stress type=\"geostatic\" region=\"lower\" surface=\"1.0\" K0=\"0.6\"/>\n");
  testing::Environment env;
  Scene scene = env.build(xml);
  Model& m = scene.simulation->model;
  m.compute_internal_force(0.0);
  const auto& b = m.bond_integration;
  double worst = 0;
  Size inside = 0, crossing = 0;
  for (Size q = 0; q < b.size(); ++q) {
    const Size p = b.pair[q];
    const Vec3 Xi = m.point_vector(m.reference_position, b.first[p]);
    const Vec3 Xj = m.point_vector(m.reference_position, b.second[p]);
    const bool both = Xi.y() < 0.4 && Xj.y() < 0.4;
    const double depth = 1.0 - 0.5 * (Xi.y() + Xj.y());
    Mat3 expected = Mat3::Zero();
    if (both) {
      expected = Mat3::Identity() * (-0.6 * 1000 * 9.81 * depth);
      expected(1, 1) = -1000 * 9.81 * depth;
    }
    (both ? inside : crossing) += 1;
    const Mat3 tau = b.piola_stress[q] * b.deformation_gradient[q].transpose();
    worst = std::max(worst, (tau - expected).norm());
  }
  INFO(inside << " bonds inside the region, " << crossing << " not; worst |tau - expected| " << worst << " Pa");
  REQUIRE(inside > 0);
  REQUIRE(crossing > 0);
  CHECK(worst < 1e-9 * 1000 * 9.81);
}
