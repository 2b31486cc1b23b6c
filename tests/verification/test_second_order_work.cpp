// Second-order work: the diagnostic's nonlocal field equals the bond sum
// sum_j dT_ij . dY_ij beta V_j computed here from the force states of two configurations,
// and splits exactly into dP:dF plus the (non-negative) stabilisation part. The
// diagnostic exists only when an output asks for its fields.
#include <catch2/catch.hpp>

#include <random>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kOutput = "<outputs><output type=\"vtk\" fields=\"second_order_work_nonlocal\"/></outputs>\n";

// Force states T_ij = w (P_i K_i^-1 xi + G_i z_ij) of every bond of point i (2D).
std::vector<Eigen::Vector2d> force_states(const Model& m, Size i) {
  std::vector<Eigen::Vector2d> T;
  const Eigen::Matrix2d Kinv = Eigen::Map<const Eigen::Matrix2d>(&m.shape_tensor_inverse[4 * i]);
  const Eigen::Matrix2d Q = m.piola_stress[i].topLeftCorner<2, 2>() * Kinv;
  const Eigen::Matrix2d F = m.deformation_gradient[i].topLeftCorner<2, 2>();
  for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
    const Index j = m.bonds.neighbor[b];
    const Eigen::Vector2d xi = (m.point_vector(m.reference_position, j) -
                                m.point_vector(m.reference_position, static_cast<Index>(i))).head<2>();
    const Eigen::Vector2d Y = (m.point_vector(m.position, j) - m.point_vector(m.position, static_cast<Index>(i))).head<2>();
    // T / omega; the bond sum multiplies by the stored weight omega beta V_j once.
    T.push_back(Q * xi + m.stabilization_modulus[i] * (Y - F * xi));
  }
  return T;
}

void deform(Model& m, std::mt19937& random, double size) {
  std::uniform_real_distribution<double> u(-size, size);
  for (Size i = 0; i < m.point_count(); ++i) {
    const double X = m.reference_position[2 * i], Y = m.reference_position[2 * i + 1];
    m.displacement[2 * i] += 0.01 * Y + u(random);
    m.displacement[2 * i + 1] += -0.005 * X + u(random);
  }
  m.update_positions();
  m.compute_internal_force(1e-3);
}
}  // namespace

TEST_CASE("the diagnostic exists only when an output asks for its fields") {
  testing::Environment env;
  CHECK(env.build(testing::block_scene(2)).simulation->diagnostics.empty());
  CHECK(env.build(testing::block_scene(2, {}, kOutput)).simulation->diagnostics.size() == 1);
}

TEST_CASE("nonlocal second-order work equals the bond sum of dT . dY and splits into dP:dF + stabilisation") {
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(2, {{"stabilization", "0.5"}, {"upper", "1 1"}}, kOutput));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::mt19937 random(9);
  deform(m, random, 1e-3);
  std::vector<std::vector<Eigen::Vector2d>> T_old(m.point_count());
  for (Size i = 0; i < m.point_count(); ++i) T_old[i] = force_states(m, i);
  const std::vector<double> x_old = m.position;
  sim.diagnostics.front()->before_step(m);
  deform(m, random, 1e-3);
  const double dt = 1e-3;
  m.time += dt;
  sim.diagnostics.front()->update(m);
  const auto& nonlocal = m.extra_fields.at("second_order_work_nonlocal").values;
  const auto& local = m.extra_fields.at("second_order_work").values;
  const auto& stab = m.extra_fields.at("second_order_work_stabilization").values;
  double worst = 0, scale = 0, min_stab = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const auto T_new = force_states(m, i);
    double sum = 0;
    Size k = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b, ++k) {
      const Index j = m.bonds.neighbor[b];
      const Eigen::Vector2d dY(m.position[2 * j] - m.position[2 * i] - (x_old[2 * j] - x_old[2 * i]),
                               m.position[2 * j + 1] - m.position[2 * i + 1] - (x_old[2 * j + 1] - x_old[2 * i + 1]));
      sum += m.bonds.weight[b] * (T_new[k] - T_old[i][k]).dot(dY);
    }
    sum /= dt * dt;
    worst = std::max(worst, std::abs(nonlocal[i] - sum));
    scale = std::max(scale, std::abs(sum));
    CHECK(nonlocal[i] == Approx(local[i] + stab[i]).epsilon(1e-12).margin(1e-12 * std::abs(sum)));
    min_stab = std::min(min_stab, stab[i]);
  }
  REQUIRE(scale > 0);
  CHECK(worst < 1e-9 * scale);
  CHECK(min_stab >= 0);
}
