// The point fields that outputs write (VTK, point tables), against the closed-form Hencky
// stress of an affine stretch-and-rotation, J != 1 (so that Cauchy, Kirchhoff and Piola
// stresses all differ): sigma = R diag(tau_A / J) R^T with tau_A = K ln J + 2G (eps_A -
// ln J / 3), eps = (ln 1.3, ln 0.8, 0). Every point has the affine F, boundary included.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "modules/output/point_fields.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

TEST_CASE("output fields: Cauchy stress, mean and deviatoric stress and J of a stretched, rotated Hencky block") {
  const double K = 1e6, G = 6e5;  // the fixture's hencky_elastic block
  testing::Environment env;
  Scene scene = env.build(testing::block_scene(2, {{"bulk", "1e6"}, {"shear", "6e5"}}));
  Model& m = scene.simulation->model;
  const double angle = std::numbers::pi / 6;
  Mat3 R = Mat3::Identity();
  R.topLeftCorner<2, 2>() << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Mat3 F = R * Vec3(1.3, 0.8, 1.0).asDiagonal();
  for (Size i = 0; i < m.point_count(); ++i) {
    const Vec3 X = m.point_vector(m.reference_position, static_cast<Index>(i));
    const Vec3 u = F * X - X;
    for (int d = 0; d < 2; ++d) m.displacement[2 * i + d] = u[d];
  }
  m.update_positions();
  m.compute_internal_force(1e-3);
  const Vec3 eps(std::log(1.3), std::log(0.8), 0.0);
  const double lnJ = eps.sum(), J = std::exp(lnJ);
  const Vec3 tau = (K * lnJ) * Vec3::Ones() + 2 * G * (eps - Vec3::Constant(lnJ / 3));
  const Mat3 sigma = R * Mat3((tau / J).asDiagonal()) * R.transpose();
  const double mean = sigma.trace() / 3;
  const double q = std::sqrt(1.5) * (sigma - mean * Mat3::Identity()).norm();
  std::map<std::string, std::vector<double>> values;
  for (const auto& f : available_point_fields(m)) f.fill(m, values[f.name]);
  double worst = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)  // row-major, as documented
        worst = std::max(worst, std::abs(values["stress"][9 * i + 3 * r + c] - sigma(r, c)) / std::abs(tau[0]));
    worst = std::max(worst, std::abs(values["mean_stress"][i] - mean) / std::abs(tau[0]));
    worst = std::max(worst, std::abs(values["deviatoric_stress"][i] - q) / std::abs(tau[0]));
    worst = std::max(worst, std::abs(values["J"][i] - J));
  }
  INFO("worst relative difference " << worst << "; sigma_xx " << sigma(0, 0) << " Pa, J " << J);
  CHECK(worst < 1e-10);
}
