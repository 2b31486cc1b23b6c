// Hencky elasticity helpers: the plane-strain closed form agrees with the general 3x3
// eigen-solver, and the stress of a stretch along fixed axes is K ln J 1 + 2 mu dev ln V.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "periporo/constitutive/hencky.hpp"

using namespace periporo;

namespace {
Mat3 stress_general(const Mat3& b, const ElasticModuli& e) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(b);
  const Vec3 eps = 0.5 * eig.eigenvalues().array().log().matrix();
  return hencky::assemble(hencky::principal_kirchhoff(eps, e), eig.eigenvectors());
}
Mat3 stress_fast(const Mat3& b, const ElasticModuli& e) {
  const auto p = hencky::decompose(b);
  return hencky::assemble(hencky::principal_kirchhoff(p.log_strain, e), p.axes);
}
}  // namespace

TEST_CASE("plane-strain closed form matches the general eigen-solver") {
  const ElasticModuli e{3.8e6, 2.2e6};
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    Mat3 F = Mat3::Identity();
    F.topLeftCorner<2, 2>() += Eigen::Matrix2d::NullaryExpr([&] { return u(random); });
    if (F.determinant() <= 0.1) continue;
    const Mat3 b = F * F.transpose();
    const Mat3 a = stress_general(b, e), c = stress_fast(b, e);
    CHECK((a - c).norm() < 1e-9 * (a.norm() + e.bulk * 1e-6));
  }
  // Repeated eigenvalues (isotropic stretch) and an exact rotation.
  for (const Mat3& F : {Mat3(1.1 * Mat3::Identity()), Mat3(Eigen::AngleAxisd(0.7, Vec3::UnitZ()))}) {
    const Mat3 b = F * F.transpose();
    CHECK((stress_general(b, e) - stress_fast(b, e)).norm() < 1e-8);
  }
}

TEST_CASE("Hencky stress of a stretch along the axes") {
  const ElasticModuli e{3.8e6, 2.2e6};
  const Vec3 stretch(1.3, 0.8, 1.05);
  const Vec3 eps = stretch.array().log();
  const double lnJ = eps.sum();
  const Mat3 expected = (e.bulk * lnJ * Mat3::Identity() +
                         2 * e.shear * Mat3((eps - Vec3::Constant(lnJ / 3)).asDiagonal()));
  const Mat3 F = stretch.asDiagonal();
  CHECK((stress_fast(F * F.transpose(), e) - expected).norm() < 1e-9 * expected.norm());
  CHECK(hencky::energy(eps, e) ==
        Approx(0.5 * e.bulk * lnJ * lnJ + e.shear * (eps - Vec3::Constant(lnJ / 3)).squaredNorm()));
}
