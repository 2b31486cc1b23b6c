// The paper's example 1 (examples/shear_bands/shear_bands.xml) at several resolutions
// and stabilisation coefficients: peak load, softening, localisation, band inclination
// and width, second-order work in the bands, wall time. The figures of
// docs/examples/shear_bands.md come from this program.
//
// usage: shear_bands_study [resolution|stabilization|bifurcation [CSV]|timing|single SPACING COEFFICIENT [YIELDING_FACTOR [MODULUS]]
//                          |bond_associated [SPACING [bond|points]]]
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "examples/shear_bands/band_analysis.hpp"
#include "examples/shear_bands/run_example.hpp"

using namespace periporo;

namespace {

void print_header() {
  std::printf("| dx (m) | points | C_s | peak (kN/m) | u at peak (m) | final (kN/m) | drop | max/mean eps_p |"
              " band angles (deg) | at u = 0.25 m | in the reference | band widths (m) | W2 band / outside (MPa/s^2) | W2<0 in band | wall (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void print_row(const shear_bands::RunResult& res) {
  const auto& r = res.report;
  std::printf("| %.4g | %zu | %.3g | %.1f | %.3f | %.1f | %.1f %% | %.1f | %.1f / %.1f | %.1f / %.1f | %.1f / %.1f | %.3f / %.3f | %.3g / %.3g | %.0f %% | %.1f |\n",
              res.spacing, res.points, res.stabilization, r.peak_force / 1e3, r.peak_displacement,
              r.final_force / 1e3, 100 * r.softening, r.max_strain / r.mean_strain, r.rising.angle_deg,
              r.falling.angle_deg, res.formation.rising.angle_deg, res.formation.falling.angle_deg, r.rising_reference.angle_deg,
              r.falling_reference.angle_deg, r.rising.width, r.falling.width, r.w2_band / 1e6, r.w2_outside / 1e6,
              100 * r.w2_negative_fraction_band, res.wall_seconds);
  std::fflush(stdout);
}

// The scene's material on the homogeneous biaxial path: when the acoustic tensor first
// becomes singular, and the band inclination it predicts.
// With `csv`, also writes every sample with the homogeneous specimen's platen force
// tau_axial / lambda_axial x 1 m (the Cauchy stress on the current width), for plotting.
void print_bifurcation(const char* csv) {
  const auto samples = shear_bands::scene_biaxial_localization(2000);
  std::printf("| axial log strain | platen u for a 2 m specimen (m) | axial stress (kPa) | min det Q / (M G) | band angle (deg) | band-mode W2 / G |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < samples.size(); k += samples.size() / 40) {
    const auto& s = samples[k];
    std::printf("| %.4f | %.4f | %.1f | %.4f | %.2f | %.4f |\n", s.axial_log_strain, shear_bands::platen_displacement(s),
                s.axial_stress / 1e3, s.min_determinant, s.band_angle_deg, s.band_mode_second_order_work);
  }
  double peak = 0;
  for (const auto& s : samples) peak = std::max(peak, s.axial_stress);
  if (csv) {
    std::FILE* out = std::fopen(csv, "w");
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", csv);
      std::exit(1);
    }
    std::fprintf(out, "axial_log_strain,platen_displacement,axial_stress,platen_force,acoustic_determinant,band_angle\n");
    for (const auto& s : samples)
      std::fprintf(out, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", s.axial_log_strain, shear_bands::platen_displacement(s),
                   s.axial_stress, s.axial_stress / std::exp(s.axial_log_strain), s.min_determinant, s.band_angle_deg);
    std::fclose(out);
  }
  std::printf("\npeak axial stress on the path: %.1f kPa\n", peak / 1e3);
  const auto* b = shear_bands::first_bifurcation(samples);
  if (!b) {
    std::printf("the acoustic tensor stays positive definite along the path\n");
    return;
  }
  std::printf("first loss of ellipticity: axial log strain %.4f (platen u = %.4f m), axial stress %.1f kPa, band %.2f deg"
              " (%.2f deg in the reference configuration)\n",
              b->axial_log_strain, shear_bands::platen_displacement(*b), b->axial_stress / 1e3, b->band_angle_deg,
              shear_bands::to_reference_inclination(*b, b->band_angle_deg));
  std::printf("Roscoe 52.5, Arthur 57.5 and Coulomb 62.5 deg at the onset are %.1f, %.1f and %.1f deg in the reference "
              "configuration\n", shear_bands::to_reference_inclination(*b, 52.5),
              shear_bands::to_reference_inclination(*b, 57.5), shear_bands::to_reference_inclination(*b, 62.5));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "resolution";
  const double sigma = shear_bands::mohr_coulomb_peak_stress(1e5, 2e4, 35);
  std::printf("homogeneous plane-strain Mohr-Coulomb peak: %.1f kN/m (1 m wide specimen)\n", sigma / 1e3);
  std::printf("Roscoe 52.5 deg, Arthur 57.5 deg, Coulomb 62.5 deg (from the horizontal)\n\n");
  if (what == "single" && argc >= 4 && argc <= 6) {
    print_header();
    print_row(shear_bands::run_example(std::atof(argv[2]), std::atof(argv[3]), 1.025, true,
                                       argc >= 5 ? std::atof(argv[4]) : 1.0, argc == 6 ? argv[5] : "elastic"));
  } else if (what == "bond_associated" && argc <= 4) {
    // The bond-associated formulation (no stabilisation): at dx (default 0.025), volume bond or points.
    const double dx = argc >= 3 ? std::atof(argv[2]) : 0.025;
    const std::string volume = argc == 4 ? argv[3] : "bond";
    print_header();
    print_row(shear_bands::run_example(dx, 0, 1.025, true, 1, "elastic", 0.25,
                                       "type=\"bond_associated\" volume=\"" + volume + "\""));
  } else if (what == "resolution") {
    print_header();
    for (double dx : {0.05, 0.025, 0.0125}) print_row(shear_bands::run_example(dx, 0.005, 1.025));
  } else if (what == "stabilization") {
    print_header();
    for (double c : {0.5, 0.1, 0.02, 0.01, 0.005, 0.002}) print_row(shear_bands::run_example(0.025, c, 1.025));
  } else if (what == "bifurcation" && argc <= 3) {
    print_bifurcation(argc == 3 ? argv[2] : nullptr);
  } else if (what == "timing") {
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      const auto res = shear_bands::run_example(0.025, 0.005, 1.025, /*analyse=*/false);
      std::printf("paper-size run (40 x 80 + platens, %zu points, 10250 steps): %d thread(s): %.2f s\n",
                  res.points, threads, res.wall_seconds);
    }
  } else {
    std::fprintf(stderr, "usage: shear_bands_study [resolution|stabilization|bifurcation [CSV]|timing|single DX C [YF [MODULUS]]|bond_associated [DX [bond|points]]]\n");
    return 2;
  }
  return 0;
}
