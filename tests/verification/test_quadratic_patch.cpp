// Quadratic patch test (docs/theory.md 8.2) and the partial-stress identity (1.7 item 2).
#include <catch2/catch.hpp>

#include <random>

#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

// u = quadratic polynomial with small amplitude; its gradient at X.
struct Quadratic {
  double eps = 1e-3;
  Mat3 gradient(const Vec3& X, int D) const {
    Mat3 H = Mat3::Zero();
    if (D == 2) {
      H(0, 0) = eps * (2 * 0.7 * X.x() + 0.4 * X.y());
      H(0, 1) = eps * (0.4 * X.x() - 2 * 0.3 * X.y());
      H(1, 0) = eps * (2 * 0.5 * X.x() + 0.9 * X.y());
      H(1, 1) = eps * (0.9 * X.x() + 2 * 0.2 * X.y());
    } else {
      const Vec3 a(0.7, -0.4, 0.3), b(0.2, 0.6, -0.5), c(-0.3, 0.1, 0.8);
      // u_k = eps * (X . A_k X) with symmetric A_k built from a, b, c.
      for (int k = 0; k < 3; ++k) H.row(k) = eps * 2 * (matrix(k) * X).transpose();
    }
    return H;
  }
  Mat3 matrix(int k) const {
    Mat3 A;
    if (k == 0) A << 0.7, 0.2, -0.1, 0.2, -0.4, 0.3, -0.1, 0.3, 0.3;
    if (k == 1) A << 0.2, 0.5, 0.1, 0.5, 0.6, -0.2, 0.1, -0.2, -0.5;
    if (k == 2) A << -0.3, 0.1, 0.4, 0.1, 0.1, 0.2, 0.4, 0.2, 0.8;
    return A;
  }
  Vec3 displacement(const Vec3& X, int D) const {
    if (D == 2)
      return eps * Vec3(0.7 * X.x() * X.x() + 0.4 * X.x() * X.y() - 0.3 * X.y() * X.y(),
                        0.5 * X.x() * X.x() + 0.9 * X.x() * X.y() + 0.2 * X.y() * X.y(), 0);
    Vec3 u;
    for (int k = 0; k < 3; ++k) u[k] = eps * X.dot(matrix(k) * X);
    return u;
  }
};

// Linear elastic stress of the displacement gradient H (the material under test).
Mat3 stress(const Mat3& H, double K, double G) {
  const Mat3 e = 0.5 * (H + H.transpose());
  return (K - 2 * G / 3) * e.trace() * Mat3::Identity() + 2 * G * e;
}

}  // namespace

TEST_CASE("quadratic patch: interior points satisfy L + b = 0 with b = -Div sigma") {
  const double K = 1e6, G = 6e5;
  for (int D : {2, 3}) {
    for (const char* stabilization : {"0", "0.5"}) {
      testing::Environment env;
      const std::string upper = D == 2 ? "2 2" : "1.4 1.4 1.4";
      Scene scene = env.build(testing::block_scene(
          D, {{"material", "linear_elastic"}, {"stabilization", stabilization}, {"upper", upper}}));
      Model& m = scene.simulation->model;
      const Quadratic q;
      for (Size i = 0; i < m.point_count(); ++i) {
        const Vec3 u = q.displacement(m.point_vector(m.reference_position, static_cast<Index>(i)), D);
        for (int d = 0; d < D; ++d) m.displacement[D * i + d] = u[d];
      }
      m.update_positions();
      m.compute_internal_force(0.0);
      // sigma is linear in X, so a central difference gives Div sigma exactly.
      const double h = 0.1;
      Vec3 div = Vec3::Zero();
      for (int j = 0; j < D; ++j) {
        Vec3 e = Vec3::Zero();
        e[j] = h;
        const Mat3 ds = stress(q.gradient(e, D), K, G) - stress(q.gradient(-e, D), K, G);
        div += ds.col(j) / (2 * h);
      }
      REQUIRE(div.norm() > 100);
      const Vec3 upper_v = D == 2 ? Vec3(2, 2, 0) : Vec3(1.4, 1.4, 1.4);
      double worst = 0;
      Size interior = 0;
      for (Size i = 0; i < m.point_count(); ++i) {
        if (!testing::is_interior(m, static_cast<Index>(i), 2 * m.horizon + 1e-9, Vec3::Zero(), upper_v)) continue;
        ++interior;
        const Vec3 L = m.point_vector(m.force_density, static_cast<Index>(i));
        worst = std::max(worst, (L - div).norm() / div.norm());
      }
      INFO("D=" << D << " stabilization=" << stabilization);
      CHECK(interior > 0);
      CHECK(worst < 1e-9);
    }
  }
}

TEST_CASE("partial stress: sum_j T_ij (x) xi_ij V_j equals P, stabilisation included") {
  for (int D : {2, 3}) {
    testing::Environment env;
    Scene scene = env.build(testing::block_scene(
        D, {{"stabilization", "0.5"}, {"jitter", "0.2"}, {"upper", D == 2 ? "1 1" : "0.6 0.6 0.6"}}));
    Model& m = scene.simulation->model;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> noise(-0.01, 0.01);
    for (auto& u : m.displacement) u = noise(random);  // non-affine: z is not zero
    m.update_positions();
    m.compute_internal_force(0.0);
    double worst = 0, z_size = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      const Mat3& F = m.deformation_gradient[i];
      const Mat3& P = m.piola_stress[i];
      Eigen::MatrixXd Kinv = Eigen::Map<const Eigen::MatrixXd>(&m.shape_tensor_inverse[D * D * i], D, D);
      Eigen::MatrixXd Q = P.topLeftCorner(D, D) * Kinv;
      Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(D, D);
      for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
        const Index j = m.bonds.neighbor[b];
        const Eigen::VectorXd xi = (m.point_vector(m.reference_position, j) -
                                    m.point_vector(m.reference_position, static_cast<Index>(i))).head(D);
        const Eigen::VectorXd Y = (m.point_vector(m.position, j) -
                                   m.point_vector(m.position, static_cast<Index>(i))).head(D);
        const Eigen::VectorXd z = Y - F.topLeftCorner(D, D) * xi;
        z_size = std::max(z_size, z.norm());
        const Eigen::VectorXd T = m.bonds.weight[b] * (Q * xi + m.stabilization_modulus[i] * z);
        sum += T * xi.transpose();
      }
      worst = std::max(worst, (sum - P.topLeftCorner(D, D)).norm() / P.norm());
    }
    INFO("D=" << D);
    CHECK(z_size > 1e-3);
    CHECK(worst < 1e-12);
  }
}
