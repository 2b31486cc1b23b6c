// The paper's example 1 at its own resolution (40 x 80 points) with stabilisation 0.01,
// run to the end of the loading: the checks that our model currently meets (see
// docs/examples/shear_bands.md for the full comparison, including what it does not yet
// reproduce).
#include <catch2/catch.hpp>

#include "examples/shear_bands/run_example.hpp"

using namespace periporo;

TEST_CASE("example 1: peak near the Mohr-Coulomb estimate, softening, two localised conjugate bands") {
  const auto result = shear_bands::run_example(0.025, 0.01, 1.025);
  const auto& r = result.report;
  const double estimate = shear_bands::mohr_coulomb_peak_stress(1e5, 2e4, 35);  // N per m, 1 m wide
  INFO("peak " << r.peak_force << " N/m at u = " << r.peak_displacement << " m; estimate " << estimate
               << "; final " << r.final_force << "; max/mean strain " << r.max_strain / r.mean_strain
               << "; bands " << r.rising.angle_deg << " / " << r.falling.angle_deg << " deg");
  CHECK(std::abs(r.peak_force - estimate) / estimate < 0.10);
  CHECK(r.peak_displacement < 0.3);  // the peak is inside the loading, not at its end
  CHECK(r.softening > 0.01);         // the load falls after the peak
  CHECK(r.max_strain > 3 * r.mean_strain);
  // Two bands, mirror images of each other, steeper than 45 deg and not steeper than the
  // Coulomb angle 45 + phi/2 = 62.5 deg.
  CHECK(r.rising.angle_deg == Approx(r.falling.angle_deg).margin(1.0));
  CHECK(r.rising.angle_deg > 45.0);
  CHECK(r.rising.angle_deg < 62.5);
}
