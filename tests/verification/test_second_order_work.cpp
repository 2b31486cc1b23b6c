// Second-order work: the diagnostic's nonlocal field equals the bond sum
// sum_j dT_ij . dY_ij beta V_j computed here from the force states of two configurations,
// and splits exactly into dP:dF plus the (non-negative) stabilisation part. The
// diagnostic exists only when an output asks for its fields.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
const char* kOutput = "<outputs><output type=\"vtk\" fields=\"second_order_work_nonlocal\"/></outputs>\n";

// Force states T_ij = w (P_i K_i^-1 xi + G_i z_ij) of every bond of point i (2D), and
// (with `part`) only their stress part P K^-1 xi (1) or their penalty part G z (2).
std::vector<Eigen::Vector2d> force_states(const Model& m, Size i, int part = 0) {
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
    const Eigen::Vector2d stress = Q * xi, penalty = m.stabilization_modulus[i] * (Y - F * xi);
    T.push_back(part == 1 ? stress : part == 2 ? penalty : Eigen::Vector2d(stress + penalty));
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
  std::vector<std::vector<Eigen::Vector2d>> T_old(m.point_count()), S_old(m.point_count());
  for (Size i = 0; i < m.point_count(); ++i) {
    T_old[i] = force_states(m, i);
    S_old[i] = force_states(m, i, 1);
  }
  const std::vector<double> x_old = m.position;
  sim.diagnostics.front()->before_step(m);
  deform(m, random, 1e-3);
  const double dt = 1e-3;
  m.time += dt;
  sim.diagnostics.front()->update(m);
  const auto& nonlocal = m.extra_fields.at("second_order_work_nonlocal").values;
  const auto& local = m.extra_fields.at("second_order_work").values;
  const auto& stab = m.extra_fields.at("second_order_work_stabilization").values;
  // The bond sums split the same way as the force state: its stress part must give the
  // diagnostic's dP:dF (a point-tensor formula), its penalty part the stabilisation part
  // (a sum of |dz|^2): two independent routes to each number.
  double worst = 0, worst_local = 0, worst_stab = 0, scale = 0, min_stab = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const auto T_new = force_states(m, i), S_new = force_states(m, i, 1);
    double sum = 0, stress_sum = 0;
    Size k = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b, ++k) {
      const Index j = m.bonds.neighbor[b];
      const Eigen::Vector2d dY(m.position[2 * j] - m.position[2 * i] - (x_old[2 * j] - x_old[2 * i]),
                               m.position[2 * j + 1] - m.position[2 * i + 1] - (x_old[2 * j + 1] - x_old[2 * i + 1]));
      sum += m.bonds.weight[b] * (T_new[k] - T_old[i][k]).dot(dY);
      stress_sum += m.bonds.weight[b] * (S_new[k] - S_old[i][k]).dot(dY);
    }
    sum /= dt * dt;
    stress_sum /= dt * dt;
    worst = std::max(worst, std::abs(nonlocal[i] - sum));
    worst_local = std::max(worst_local, std::abs(local[i] - stress_sum));
    worst_stab = std::max(worst_stab, std::abs(stab[i] - (sum - stress_sum)));
    scale = std::max(scale, std::abs(sum));
    min_stab = std::min(min_stab, stab[i]);
  }
  INFO("scale " << scale << ": nonlocal " << worst << ", local " << worst_local << ", stabilisation " << worst_stab);
  REQUIRE(scale > 0);
  CHECK(worst < 1e-9 * scale);
  CHECK(worst_local < 1e-9 * scale);
  CHECK(worst_stab < 1e-9 * scale);
  CHECK(min_stab >= 0);
}

namespace {
// Every point carried by the affine map x = A X (the same map at every point, so F = A).
void place_affine(Model& m, const Eigen::Matrix2d& A) {
  for (Size i = 0; i < m.point_count(); ++i) {
    const Eigen::Vector2d X(m.reference_position[2 * i], m.reference_position[2 * i + 1]);
    const Eigen::Vector2d u = A * X - X;
    m.displacement[2 * i] = u.x();
    m.displacement[2 * i + 1] = u.y();
  }
  m.update_positions();
  m.compute_internal_force(1e-3);
}
}  // namespace

TEST_CASE("objective second-order work: zero for a rigid rotation of a stressed state, e:D:e for a small "
          "elastic increment from F = 1") {
  testing::Environment env;
  const char* output = "<outputs><output type=\"vtk\" fields=\"second_order_work_objective\"/></outputs>\n";
  Scene scene = env.build(testing::block_scene(2, {{"upper", "1 1"}}, output));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  auto& diagnostic = *sim.diagnostics.front();
  const auto& objective = m.extra_fields.at("second_order_work_objective").values;
  const auto& nominal = m.extra_fields.at("second_order_work").values;
  const double dt = 1e-3;

  // A stretched state (stress of order 1e4 Pa), then rotated rigidly by 1e-3 rad.
  Eigen::Matrix2d stretch;
  stretch << 1.02, 0.01, 0.0, 0.99;
  place_affine(m, stretch);
  diagnostic.before_step(m);
  const double angle = 1e-3;
  place_affine(m, Eigen::Rotation2Dd(angle).toRotationMatrix() * stretch);
  m.time += dt;
  diagnostic.update(m);
  double worst_objective = 0, least_nominal = 1e300;
  for (Size i = 0; i < m.point_count(); ++i) {
    worst_objective = std::max(worst_objective, std::abs(objective[i]));
    least_nominal = std::min(least_nominal, std::abs(nominal[i]));
  }
  INFO("objective " << worst_objective << " (point 0: " << objective[0] << "), nominal at least " << least_nominal
                     << " Pa/s^2");
  // dP:dF of a rotation is of order |P| angle^2 / dt^2, the objective form must vanish to
  // the order of the midpoint rule (angle^3).
  CHECK(least_nominal > 1e3);
  CHECK(worst_objective < 1e-2 * least_nominal);

  // Small strain from the unstressed state: dtau^J : d = e : D : e = K tr(e)^2 + 2G |dev e|^2,
  // with plane strain (e_zz = 0).
  const double K = 1e6, G = 6e5;
  place_affine(m, Eigen::Matrix2d::Identity());
  diagnostic.before_step(m);
  Eigen::Matrix2d e;
  e << 2e-6, 1e-6, 1e-6, -3e-6;
  place_affine(m, Eigen::Matrix2d::Identity() + e);
  m.time += dt;
  diagnostic.update(m);
  const double tr = e.trace();
  const Mat3 e3 = (Mat3() << e(0, 0), e(0, 1), 0, e(1, 0), e(1, 1), 0, 0, 0, 0).finished();
  const double expected = (K * tr * tr + 2 * G * (e3 - tr / 3 * Mat3::Identity()).squaredNorm()) / (dt * dt);
  for (Size i = 0; i < m.point_count(); i += 7) CHECK(objective[i] == Approx(expected).epsilon(1e-4));
}

TEST_CASE("second-order work over an interval: the increments start at the snapshot 1/2 to 3/2 interval back") {
  // A strain that oscillates in time, so that the value depends on where the increment
  // starts: eps(t) = e sin(omega t). Snapshots every 4 steps (interval 4 dt).
  testing::Environment env;
  const char* extra =
      "<outputs><output type=\"vtk\" fields=\"second_order_work_objective\"/></outputs>\n"
      "<diagnostics><diagnostic type=\"second_order_work\" interval=\"4e-3\"/></diagnostics>\n";
  Scene scene = env.build(testing::block_scene(2, {{"upper", "1 1"}}, extra));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  auto& diagnostic = *sim.diagnostics.front();
  const auto& objective = m.extra_fields.at("second_order_work_objective").values;
  const double dt = 1e-3, omega = 300, K = 1e6, G = 6e5;
  Eigen::Matrix2d e;
  e << 2e-6, 1e-6, 1e-6, -3e-6;
  auto strain_at = [&](double t) { return Eigen::Matrix2d(e * std::sin(omega * t)); };
  // e:D:e in plane strain for a 2D strain increment.
  auto work = [&](const Eigen::Matrix2d& d) {
    const Mat3 d3 = (Mat3() << d(0, 0), d(0, 1), 0, d(1, 0), d(1, 1), 0, 0, 0, 0).finished();
    const double tr = d.trace();
    return K * tr * tr + 2 * G * (d3 - tr / 3 * Mat3::Identity()).squaredNorm();
  };
  m.time = 0;
  for (int n = 0; n < 11; ++n) {  // steps to t = 11 dt
    place_affine(m, Eigen::Matrix2d::Identity() + strain_at(m.time));
    diagnostic.before_step(m);  // snapshots at t = 0, 4 dt, 8 dt
    m.time = (n + 1) * dt;
  }
  place_affine(m, Eigen::Matrix2d::Identity() + strain_at(m.time));
  diagnostic.update(m);
  // At 11 dt the newest snapshot (8 dt) is 3 dt back, not less than half the interval.
  const double start = 8 * dt, span = m.time - start;
  const double expected = work(strain_at(m.time) - strain_at(start)) / (span * span);
  const double one_step = work(strain_at(m.time) - strain_at(m.time - dt)) / (dt * dt);
  REQUIRE(std::abs(expected - one_step) > 0.1 * std::abs(one_step));  // the choice matters
  for (Size i = 0; i < m.point_count(); i += 7) CHECK(objective[i] == Approx(expected).epsilon(1e-3));
}
