// Loss of ellipticity (periporo/constitutive/localization.hpp) against closed forms:
// the acoustic tensor of isotropic elasticity, and the small-strain Drucker-Prager
// elastoplastic tangent D - (D:m)(n:D)/(3G + K a1 a3 + a2 h) built here from the
// yield and potential gradients, independently of the plugin's return map.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "material_fixture.hpp"
#include "periporo/constitutive/localization.hpp"

using namespace periporo;

namespace {

constexpr double K = 3.8e6, G = 2.2e6;

// Small-strain tangent as a NominalTangent (P = sigma, F - 1 = grad u at small strain).
NominalTangent small_strain_tangent(const Eigen::Matrix3d& D_m, const Eigen::Matrix3d& n_D, double denominator) {
  NominalTangent A = NominalTangent::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          double d = K * (i == j) * (k == l) + G * ((i == k) * (j == l) + (i == l) * (j == k)) -
                     2.0 / 3.0 * G * (i == j) * (k == l);
          if (denominator != 0) d -= D_m(i, j) * n_D(k, l) / denominator;
          A(3 * i + j, 3 * k + l) = d;
        }
  return A;
}

}  // namespace

TEST_CASE("isotropic elasticity at F = 1: det Q = (K + 4G/3) G for every normal") {
  const auto material = testing::make_material("elastic", "hencky_elastic",
                                               {{"bulk_modulus", "3.8e6"}, {"shear_modulus", "2.2e6"}});
  const MaterialPoint point(*material);
  const NominalTangent A = nominal_tangent(point, Mat3::Identity());
  for (double a : {0.0, 0.3, 1.0, 2.0})
    CHECK(acoustic_determinant(A, a) / ((K + 4 * G / 3) * G) == Approx(1.0).epsilon(1e-6));
  CHECK(scan_in_plane(A, Mat3::Identity(), material->elastic_moduli()).min_determinant ==
        Approx(1.0).epsilon(1e-6));
  // The closed form, built independently, gives the same tensor.
  CHECK((A - small_strain_tangent(Mat3::Zero(), Mat3::Zero(), 0)).norm() < 1e-6 * K);
}

TEST_CASE("Drucker-Prager in plane-strain compression: the finite-difference tangent of the return map "
          "matches the small-strain elastoplastic tangent, and so do the band normal and the sign of det Q") {
  // Stresses of order 100 Pa against moduli of MPa: strains of 1e-5, where the finite-
  // strain model must agree with the small-strain closed form to about 1e-4.
  const double a1 = 0.6, a2 = 1.5, a3 = 0.2, c0 = 20, p0 = 100;
  for (double h : {0.0, -4e6}) {
    const auto material = testing::make_material(
        "drucker_prager", "drucker_prager",
        {{"bulk_modulus", "3.8e6"}, {"shear_modulus", "2.2e6"}, {"cohesion", std::to_string(c0)},
         {"residual_cohesion", "1"}, {"softening_modulus", std::to_string(h)}, {"a1", std::to_string(a1)},
         {"a2", std::to_string(a2)}, {"a3", std::to_string(a3)}});
    MaterialPoint point(*material);
    for (int n = 1; n <= 10; ++n) point.mixed_step({true, true, false}, Vec3(-p0 * n / 10, -p0 * n / 10, 0));
    // Axial compression to the cone, then a few steps of plastic flow. The last step is
    // tiny (1e-9 against elastic strains of 1e-5), so that the algorithmic tangent of the
    // return map equals the continuum one to about 1e-4.
    // The plugin's outputs: cohesion (3), yielded in the last step (4).
    // Strain control on both in-plane axes (the lateral stretch held): a softening point
    // under lateral stress control has no unique step.
    double axial = std::log(point.deformation_gradient()(0, 0));
    const double lateral = std::log(point.deformation_gradient()(1, 1));
    for (int n = 0; n < 5000 && point.outputs()[4] == 0; ++n)
      point.mixed_step({false, false, false}, Vec3(axial -= 2e-8, lateral, 0));
    for (int n = 0; n < 3; ++n) point.mixed_step({false, false, false}, Vec3(axial -= 1e-8, lateral, 0));
    const MaterialPoint before = point;
    point.mixed_step({false, false, false}, Vec3(axial -= 1e-9, lateral, 0));
    const Mat3 sigma = point.kirchhoff_stress();
    const double p = sigma.trace() / 3;
    const Mat3 s = sigma - p * Mat3::Identity();
    const double q = std::sqrt(1.5) * s.norm();
    REQUIRE(point.outputs()[4] == 1);
    REQUIRE(q + a1 * p == Approx(a2 * point.outputs()[3]).epsilon(1e-6));  // on the cone
    const Mat3 D_m = 2 * G * 1.5 / q * s + K * a3 * Mat3::Identity();
    const Mat3 n_D = 2 * G * 1.5 / q * s + K * a1 * Mat3::Identity();
    const NominalTangent exact = small_strain_tangent(D_m, n_D, 3 * G + K * a1 * a3 + a2 * h);
    const NominalTangent A = nominal_tangent(before, point.deformation_gradient(), 1.0, 1e-12);
    const double scale = (K + 4 * G / 3) * G;
    for (double a = 0; a < std::numbers::pi; a += 0.05)
      CHECK(acoustic_determinant(A, a) / scale == Approx(acoustic_determinant(exact, a) / scale).margin(2e-3));
    const auto fd = scan_in_plane(A, point.deformation_gradient(), material->elastic_moduli());
    const auto cf = scan_in_plane(exact, Mat3::Identity(), material->elastic_moduli());
    INFO("h = " << h << ": min det " << fd.min_determinant << " (closed form " << cf.min_determinant << "), normal "
                << fd.normal_angle_deg << " (" << cf.normal_angle_deg << ") deg");
    CHECK(fd.min_determinant == Approx(cf.min_determinant).margin(2e-3));
    // The minimisers come in conjugate pairs (a, 180 - a) of equal determinant.
    const double apart = std::min(std::abs(std::remainder(fd.normal_angle_deg - cf.normal_angle_deg, 180.0)),
                                  std::abs(std::remainder(fd.normal_angle_deg + cf.normal_angle_deg, 180.0)));
    CHECK(apart < 0.5);
    // Perfect plasticity with these coefficients stays elliptic; steep softening does not.
    if (h == 0) CHECK(cf.min_determinant > 0);
    else CHECK(cf.min_determinant < 0);
  }
}
