// Affine patch test (docs/theory.md 8.1): for x = F0 X + c the nonlocal deformation
// gradient equals F0 at every point (interior and boundary, any influence function and
// partial-volume rule, regular or jittered lattice), and on a uniform lattice the
// internal force of interior points vanishes to round-off.
#include <catch2/catch.hpp>

#include "periporo/mechanics/deformation_gradient.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

Mat3 affine_map(int D) {
  Mat3 F0 = Mat3::Identity();
  if (D == 2) {
    F0.topLeftCorner<2, 2>() << 1.6, 0.9, -0.2, 0.7;  // stretch 60 %, shear 0.9, det 1.3
  } else {
    F0 << 1.5, 0.8, -0.3, 0.1, 0.6, 0.4, 0.2, -0.5, 1.3;
  }
  return F0;
}

void impose_affine(Model& m, const Mat3& F0) {
  const Vec3 c(0.3, -0.2, 0.1);
  for (Size i = 0; i < m.point_count(); ++i) {
    const Vec3 x = F0 * m.point_vector(m.reference_position, static_cast<Index>(i)) + c;
    for (int d = 0; d < m.dimension; ++d) {
      m.position[m.dimension * i + d] = x[d];
      m.displacement[m.dimension * i + d] = x[d] - m.reference_position[m.dimension * i + d];
    }
  }
}

double max_relative_F_error(const Model& m, const Mat3& F0) {
  double worst = 0;
  for (const Mat3& F : m.deformation_gradient) worst = std::max(worst, (F - F0).norm() / F0.norm());
  return worst;
}

}  // namespace

TEST_CASE("affine patch: F equals the affine map at every point") {
  for (int D : {2, 3}) {
    for (const char* rule : {"none", "linear", "linear_extended"}) {
      for (const char* influence : {"constant", "conical", "gaussian"}) {
        for (const char* jitter : {"0", "0.25"}) {
          testing::Environment env;
          Scene scene = env.build(testing::block_scene(
              D, {{"partial_volume", rule}, {"influence", influence}, {"jitter", jitter},
                  {"upper", D == 2 ? "1.2 0.8" : "0.7 0.6 0.6"}}));
          Model& m = scene.simulation->model;
          const Mat3 F0 = affine_map(D);
          impose_affine(m, F0);
          compute_deformation_gradient(m);
          INFO("D=" << D << " partial_volume=" << rule << " influence=" << influence
                    << " jitter=" << jitter);
          CHECK(max_relative_F_error(m, F0) < 1e-12);
        }
      }
    }
  }
}

TEST_CASE("affine patch: the interior force of a uniform lattice vanishes") {
  for (int D : {2, 3}) {
    for (const char* stabilization : {"0", "0.5"}) {
      for (const char* material : {"hencky_elastic", "linear_elastic"}) {
        testing::Environment env;
        Scene scene = env.build(testing::block_scene(
            D, {{"stabilization", stabilization}, {"material", material},
                {"upper", D == 2 ? "2 2" : "1.4 1.4 1.4"}}));
        Model& m = scene.simulation->model;
        Mat3 F0 = Mat3::Identity();
        F0.topLeftCorner(D, D) += 0.05 * affine_map(D).topLeftCorner(D, D);  // moderate strain
        impose_affine(m, F0);
        m.compute_internal_force(0.0);
        double P_norm = 0;
        for (const Mat3& P : m.piola_stress) P_norm = std::max(P_norm, P.norm());
        REQUIRE(P_norm > 1e4);  // the block is really stressed
        const double margin = 2 * m.horizon + 1e-9;  // own family and neighbours' complete
        const Vec3 upper = D == 2 ? Vec3(2, 2, 0) : Vec3(1.4, 1.4, 1.4);
        Size interior = 0;
        double worst = 0;
        for (Size i = 0; i < m.point_count(); ++i) {
          if (!testing::is_interior(m, static_cast<Index>(i), margin, Vec3::Zero(), upper)) continue;
          ++interior;
          const double L = m.point_vector(m.force_density, static_cast<Index>(i)).norm();
          worst = std::max(worst, L * m.horizon / P_norm);
        }
        INFO("D=" << D << " stabilization=" << stabilization << " material=" << material);
        CHECK(interior > 0);
        CHECK(worst < 1e-10);
      }
    }
  }
}
