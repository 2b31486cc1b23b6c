// Stability stress tests (docs/verification.md, "Stability"): time-step limits against
// the estimate, zero-energy modes with and without stabilisation, a long undamped run,
// large compression and extension, near-incompressibility.
//
// usage: stability_study [time_step|zero_energy|long_run|large_strain|all] [--long-steps N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "stability.hpp"

using namespace periporo;
using namespace periporo::verification;

namespace {

void time_steps() {
  std::printf("## Time-step limit (2D block 20 x 20 between platens, random velocities 1 mm/s RMS)\n\n");
  std::printf("| material | nu | C_s | m | estimate (s) | 2/omega_max (s) | empirical (s) | empirical / estimate | 2/omega_max / estimate |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const bool plastic : {false, true})
    for (const double nu : {0.3, 0.495})
      for (const double cs : {0.0, 0.02, 0.5}) {
        for (const double ratio : {3.015}) {
          StabilityCase c;
          c.plastic = plastic;
          c.discretization.poisson = nu;
          c.discretization.stabilization = cs;
          c.discretization.ratio = ratio;
          const StepLimit s = time_step_limit(c);
          std::printf("| %s | %.3g | %.3g | %.3f | %.4g | %.4g | %.4g | %.3f | %.3f |\n",
                      plastic ? "Drucker-Prager, softening" : "Hencky", nu, cs, ratio, s.estimate,
                      s.power_iteration, s.empirical, s.empirical / s.estimate, s.power_iteration / s.estimate);
          std::fflush(stdout);
        }
      }
  for (const double ratio : {2.015, 4.015}) {
    StabilityCase c;
    c.discretization.ratio = ratio;
    const StepLimit s = time_step_limit(c);
    std::printf("| %s | %.3g | %.3g | %.3f | %.4g | %.4g | %.4g | %.3f | %.3f |\n", "Hencky", 0.3, 0.5, ratio,
                s.estimate, s.power_iteration, s.empirical, s.empirical / s.estimate, s.power_iteration / s.estimate);
  }
  std::printf("\n");
}

void zero_energy() {
  std::printf("## Zero-energy modes (free 20 x 20 block, random velocities, undamped; t2 = 10 t1)\n\n");
  std::printf("| C_s | jitter | RMS non-affine z at t1 (m) | at t2 (m) | growth t1 -> t2 | energy drift |\n|---|---|---|---|---|---|\n");
  for (const double jitter : {0.0, 0.2})
    for (const double cs : {0.0, 0.02, 0.1, 0.5}) {
      const ModeGrowth g = zero_energy_modes(cs, jitter, 20);
      std::printf("| %.3g | %.2g | %.4g | %.4g | %.2f | %.2g |\n", cs, jitter, g.rms_t1, g.rms_t2, g.rms_t2 / g.rms_t1,
                  g.energy_drift);
      std::fflush(stdout);
    }
  std::printf("\n");
}

void long_run(long steps) {
  double wall = 0;
  const double drift = long_run_energy_drift(8, steps, wall);
  std::printf("## Long undamped run\n\n8 x 8 Hencky block, C_s = 0.5, %ld steps at 0.5 x estimate: worst energy drift %.3g, wall %.1f s\n\n",
              steps, drift, wall);
}

void large_strain() {
  std::printf("## Large uniaxial strain (laterally constrained Hencky block, 10 x 10, automatic step)\n\n");
  std::printf("| stretch | nu | stable | steps | interior F_yy | interior sigma_yy (mean, MPa) | Hencky (MPa) | worst error | message |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const double nu : {0.3, 0.495})
    for (const double lambda : {0.3, 0.5, 0.8, 2.5}) {
      const LargeStrain r = large_uniaxial_strain(lambda, nu, 10);
      std::printf("| %.2g | %.3g | %s | %ld | %.4f | %.4g | %.4g | %.3g | %s |\n", lambda, nu, r.stable ? "yes" : "no", r.steps,
                  r.mean_stretch, r.mean_sigma / 1e6, r.analytic_sigma / 1e6, r.stress_error, r.message.substr(0, 160).c_str());
      std::fflush(stdout);
    }
  std::printf("\nResolution (stretch 0.3, nu = 0.3):\n\n| cells | interior F_yy | interior sigma_yy (MPa) | Hencky (MPa) | worst error |\n|---|---|---|---|---|\n");
  for (const int cells : {10, 20, 40}) {
    const LargeStrain r = large_uniaxial_strain(0.3, 0.3, cells);
    std::printf("| %d | %.4f | %.4g | %.4g | %.3g |\n", cells, r.mean_stretch, r.mean_sigma / 1e6, r.analytic_sigma / 1e6,
                r.stress_error);
    std::fflush(stdout);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  long steps = 1'000'000;
  for (int k = 2; k + 1 < argc; ++k)
    if (std::strcmp(argv[k], "--long-steps") == 0) steps = std::atol(argv[k + 1]);
  if (what == "time_step" || what == "all") time_steps();
  if (what == "zero_energy" || what == "all") zero_energy();
  if (what == "large_strain" || what == "all") large_strain();
  if (what == "long_run" || what == "all") long_run(steps);
  if (what != "all" && what != "time_step" && what != "zero_energy" && what != "long_run" && what != "large_strain") {
    std::fprintf(stderr, "usage: stability_study [time_step|zero_energy|long_run|large_strain|all] [--long-steps N]\n");
    return 2;
  }
  return 0;
}
