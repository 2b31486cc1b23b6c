// Short-range contact (modules/boundary/short_range_contact.cpp): two unbonded blocks
// (a gap wider than the horizon) are pushed towards each other and released. With
// contact they collide and rebound without passing through each other, and the total
// momentum is conserved through the impact (pairwise equal and opposite forces); without
// contact the same blocks interpenetrate.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/base/temporary_directory.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

struct Impact {
  double momentum_drift = 0;  // largest |P(t) - P(release)| / |P(release)|
  double smallest_gap = 1e9;  // min over time of (min x of B) - (max x of A)
  double final_gap = 0;
  double mean_vx_a = 0, mean_vx_b = 0;  // at the end
};

Impact collide(bool contact) {
  const std::string extra =
      "<regions>\n"
      "  <region name=\"a\"><box lower=\"-1 -1\" upper=\"1 2\"/></region>\n"
      "  <region name=\"b\"><box lower=\"1.2 -1\" upper=\"3 2\"/></region>\n"
      "</regions>\n"
      "<boundary_conditions>\n"
      "  <boundary name=\"push\" type=\"prescribed_velocity\" region=\"a\" component=\"x\" value=\"5\"/>\n"
      "  <boundary name=\"push\" type=\"prescribed_velocity\" region=\"b\" component=\"x\" value=\"-2\"/>\n" +
      std::string(contact ? "  <boundary type=\"short_range_contact\" region=\"all\"/>\n" : "") +
      "</boundary_conditions>\n"
      "<events><event time=\"0.01\" remove_boundary=\"push\"/></events>\n";
  std::string xml = testing::block_scene(2, {{"upper", "1 0.5"}, {"end_time", "0.25"}, {"stabilization", "0.5"}}, extra);
  // A second body: block B, 0.5 m to the right (no bond crosses the gap: horizon 0.30 m).
  xml.replace(xml.find("</body>"), 7, "</body><body material=\"m\"><box lower=\"1.5 0\" upper=\"2.5 0.5\"/></body>");
  testing::Environment env;
  Scene scene = env.build(xml);
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  const auto momentum = [&] {
    double p = 0;
    for (Size i = 0; i < m.point_count(); ++i) p += m.density[i] * m.volume[i] * m.velocity[2 * i];
    return p;
  };
  Impact r;
  double released = 0;
  const TemporaryDirectory scratch("periporo_contact");
  sim.run(scratch.path(), [&](const Progress& p) {
    double max_a = -1e9, min_b = 1e9;
    for (Size i = 0; i < m.point_count(); ++i)
      (m.reference_position[2 * i] < 1.2 ? max_a : min_b) =
          m.reference_position[2 * i] < 1.2 ? std::max(max_a, m.position[2 * i]) : std::min(min_b, m.position[2 * i]);
    r.smallest_gap = std::min(r.smallest_gap, min_b - max_a);
    r.final_gap = min_b - max_a;
    if (p.time <= 0.01 + 1e-9) return;
    if (released == 0) released = momentum();
    r.momentum_drift = std::max(r.momentum_drift, std::abs(momentum() - released) / std::abs(released));
  });
  double na = 0, nb = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const bool in_a = m.reference_position[2 * i] < 1.2;
    (in_a ? r.mean_vx_a : r.mean_vx_b) += m.velocity[2 * i];
    (in_a ? na : nb) += 1;
  }
  r.mean_vx_a /= na;
  r.mean_vx_b /= nb;
  return r;
}

}  // namespace

TEST_CASE("unbonded blocks collide and rebound with contact, conserving momentum") {
  const Impact r = collide(true);
  INFO("momentum drift " << r.momentum_drift << ", smallest gap " << r.smallest_gap << " m, final gap "
                         << r.final_gap << " m, mean vx a " << r.mean_vx_a << ", b " << r.mean_vx_b);
  CHECK(r.momentum_drift < 1e-10);
  CHECK(r.smallest_gap > 0.02);         // the points of B stay to the right of those of A
  CHECK(r.mean_vx_a < r.mean_vx_b);     // moving apart again after the impact
  CHECK(r.final_gap > r.smallest_gap);  // and separating
}

TEST_CASE("without contact the same blocks pass through each other") {
  const Impact r = collide(false);
  INFO("smallest gap " << r.smallest_gap << " m, final gap " << r.final_gap);
  CHECK(r.smallest_gap < -0.5);
}
