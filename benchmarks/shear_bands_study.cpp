// The paper's example 1 (examples/shear_bands/shear_bands.xml) at several resolutions
// and stabilisation coefficients: peak load, softening, localisation, band inclination
// and width, second-order work in the bands, wall time. The figures of
// docs/examples/shear_bands.md come from this program.
//
// usage: shear_bands_study [resolution|stabilization|timing|single SPACING COEFFICIENT [YIELDING_FACTOR [MODULUS]]]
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
              " band angles (deg) | band widths (m) | W2 band / outside (MPa/s^2) | W2<0 in band | wall (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void print_row(const shear_bands::RunResult& res) {
  const auto& r = res.report;
  std::printf("| %.4g | %zu | %.3g | %.1f | %.3f | %.1f | %.1f %% | %.1f | %.1f / %.1f | %.3f / %.3f | %.3g / %.3g | %.0f %% | %.1f |\n",
              res.spacing, res.points, res.stabilization, r.peak_force / 1e3, r.peak_displacement,
              r.final_force / 1e3, 100 * r.softening, r.max_strain / r.mean_strain, r.rising.angle_deg,
              r.falling.angle_deg, r.rising.width, r.falling.width, r.w2_band / 1e6, r.w2_outside / 1e6,
              100 * r.w2_negative_fraction_band, res.wall_seconds);
  std::fflush(stdout);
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
  } else if (what == "resolution") {
    print_header();
    for (double dx : {0.05, 0.025, 0.0125}) print_row(shear_bands::run_example(dx, 0.02, 1.025));
  } else if (what == "stabilization") {
    print_header();
    for (double c : {0.5, 0.1, 0.05, 0.02, 0.01}) print_row(shear_bands::run_example(0.025, c, 1.025));
  } else if (what == "timing") {
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      const auto res = shear_bands::run_example(0.025, 0.02, 1.025, /*analyse=*/false);
      std::printf("paper-size run (40 x 80 + platens, %zu points, 10250 steps): %d thread(s): %.2f s\n",
                  res.points, threads, res.wall_seconds);
    }
  } else {
    std::fprintf(stderr, "usage: shear_bands_study [resolution|stabilization|timing|single DX C [YF [MODULUS]]]\n");
    return 2;
  }
  return 0;
}
