// The paper's example 1 at its own resolution (40 x 80 points, the scene's stabilisation
// 0.005), run to the end of the loading, against two independent predictions: the
// homogeneous plane-strain Mohr-Coulomb peak load, and the continuum localisation
// analysis of the same material on the biaxial path (acoustic tensor, bifurcation.hpp),
// which says when a band can first form and at what inclination. See
// docs/examples/shear_bands.md for the full comparison, including what it does not
// reproduce.
#include <catch2/catch.hpp>

#include <cmath>

#include "examples/shear_bands/run_example.hpp"

using namespace periporo;

TEST_CASE("example 1: peak near the Mohr-Coulomb estimate and the continuum bifurcation, softening, two "
          "conjugate bands at the predicted inclination") {
  const auto result = shear_bands::run_example(0.025, 0.005, 1.025);
  const auto& r = result.report;
  const auto& formed = result.formation;  // at u = 0.25 m, just after the bands form

  // The continuum prediction, from a single material point of the scene's material.
  const auto samples = shear_bands::scene_biaxial_localization(1000);
  const auto* onset = shear_bands::first_bifurcation(samples);
  REQUIRE(onset != nullptr);
  const double u_onset = shear_bands::platen_displacement(*onset);  // 2 m specimen
  // The inclination the continuum gives at u = 0.25 m, where the bands are measured.
  double angle_at_formation = onset->band_angle_deg;
  for (const auto& s : samples)
    if (shear_bands::platen_displacement(s) <= 0.25) angle_at_formation = s.band_angle_deg;

  const double estimate = shear_bands::mohr_coulomb_peak_stress(1e5, 2e4, 35);  // N per m, 1 m wide
  INFO("peak " << r.peak_force << " N/m at u = " << r.peak_displacement << " m; estimate " << estimate
               << "; continuum onset at u = " << u_onset << " m; final " << r.final_force << "; max/mean strain "
               << r.max_strain / r.mean_strain << "; bands at u = 0.25 m " << formed.rising.angle_deg << " / "
               << formed.falling.angle_deg << " deg, continuum " << angle_at_formation << " deg");
  CHECK(std::abs(r.peak_force - estimate) / estimate < 0.10);
  // The load peaks where the material first allows a band: within 0.05 m of platen travel
  // (2.5 % axial strain; the 80 x 160 run peaks 0.04 m early, docs/examples/shear_bands.md).
  CHECK(std::abs(r.peak_displacement - u_onset) < 0.05);
  CHECK(r.softening > 0.03);  // and falls after it
  CHECK(r.max_strain > 3 * r.mean_strain);
  // Two mirror-image bands. Measured at u = 0.25 m in the current configuration: within
  // 3 deg of the continuum inclination there (the resolution study gives 49.4, 51.8 and
  // 53.1 deg at 20 x 40, 40 x 80 and 80 x 160 points against 54.1).
  CHECK(formed.rising.angle_deg == Approx(formed.falling.angle_deg).margin(1.0));
  CHECK(std::abs(formed.rising.angle_deg - angle_at_formation) < 3.0);
  // A band is a material line, and the specimen turns it as it shortens: in the reference
  // configuration, at the end, the bands must lie between the Roscoe and Coulomb angles
  // carried back to the reference by the homogeneous stretches at the onset
  // (52.5 -> 58.3, 62.5 -> 67.3 deg), and within 3 deg of the continuum band (59.7).
  const double roscoe = shear_bands::to_reference_inclination(*onset, 45 + 15 / 2.0);
  const double coulomb = shear_bands::to_reference_inclination(*onset, 45 + 35 / 2.0);
  const double continuum = shear_bands::to_reference_inclination(*onset, onset->band_angle_deg);
  INFO("reference configuration: bands " << r.rising_reference.angle_deg << " / " << r.falling_reference.angle_deg
                                        << " deg, continuum " << continuum << ", Roscoe " << roscoe << ", Coulomb "
                                        << coulomb);
  CHECK(r.rising_reference.angle_deg == Approx(r.falling_reference.angle_deg).margin(1.0));
  CHECK(r.rising_reference.angle_deg > roscoe);
  CHECK(r.rising_reference.angle_deg < coulomb);
  CHECK(std::abs(r.rising_reference.angle_deg - continuum) < 3.0);
  // The continuum band itself lies between the two angles at its onset.
  CHECK(onset->band_angle_deg > 52.5);
  CHECK(onset->band_angle_deg < 62.5);
  // Second-order work at the end, objective form over 1/16 s (the scene's diagnostics):
  // negative on the band arms at most points and on average, positive outside. At this
  // resolution only: at 80 x 160 the band cores turn slightly positive
  // (docs/examples/shear_bands.md).
  INFO("W2 band arms " << r.w2_band << ", outside " << r.w2_outside << " Pa/s^2; negative at "
                       << 100 * r.w2_negative_fraction_band << " % of band-arm points");
  CHECK(r.w2_band < 0);
  CHECK(r.w2_outside > 0);
  CHECK(r.w2_negative_fraction_band > 0.6);
}
