// Numerical stability stress tests (issue 6, docs/theory.md 5.2 and 2.2): the empirical
// stability limit of the time step against the program's estimate, the exact linear
// limit 2 / omega_max from power iteration, zero-energy-mode growth with and without
// stabilisation, long-run energy drift, large compression and extension, and
// near-incompressibility.
#pragma once

#include <string>

#include "problem.hpp"

namespace periporo::verification {

// A block of `cells` x `cells` points, Hencky elastic (nu from the Case) or softening
// Drucker-Prager under platen compression ("plastic").
struct StabilityCase {
  Case discretization;
  bool plastic = false;
  int cells = 20;
  long steps = 3000;  // length of each trial run
  int dimension = 2;  // 3: a cube, the platens holding x and z
};

struct StepLimit {
  double estimate = 0;        // stable_time_step(model): the program's estimate (s)
  double power_iteration = 0; // 2 / omega_max of the linearised operator at t = 0 (s)
  double empirical = 0;       // largest dt (bisection, 1 % apart) that stays bounded (s)
  int trials = 0;
};
StepLimit time_step_limit(const StabilityCase& c);
// The estimate and 2 / omega_max only (no bisection), elastic, by `iterations` power
// iterations (the Rayleigh quotient approaches omega_max^2 from below: the limit found
// is at or above the true one).
StepLimit linear_time_step_limit(const StabilityCase& c, int iterations);

// Runs `steps` steps at dt = factor x estimate; returns an empty string if the run stayed
// bounded, else the program's message (RunError) or why it was judged unstable.
std::string run_at_factor(const StabilityCase& c, double factor);

// Zero-energy modes: random velocities (1 mm/s RMS) in a free, stress-free block,
// undamped. Returns the RMS non-affine bond displacement |y_j - y_i - F_i xi| at t1 and at t2 = 10 t1; bounded modes give a
// ratio near 1 (oscillation), zero-energy modes grow linearly (ratio near 10).
struct ModeGrowth {
  double rms_t1 = 0, rms_t2 = 0, energy_drift = 0;
};
ModeGrowth zero_energy_modes(double stabilization, double jitter, int cells);

// Undamped elastic block (cells x cells) with a smooth initial velocity field, `steps`
// steps at the scene's automatic time step: worst relative drift of the total energy.
double long_run_energy_drift(int cells, long steps, double& wall_seconds);

// Uniaxial strain to stretch `lambda` (0.3: J = 0.3 in compression; 2.5 in extension)
// of a laterally constrained Hencky block driven through its top layer: relative error
// of the interior vertical Cauchy stress against the Hencky closed form, and whether the
// run at the automatic (reference-configuration) time step stayed stable.
struct LargeStrain {
  double stress_error = 0;
  double mean_stretch = 0;     // interior F_yy, against lambda
  double mean_sigma = 0, analytic_sigma = 0;  // interior sigma_yy (Pa)
  bool stable = true;
  std::string message;
  long steps = 0;
};
LargeStrain large_uniaxial_strain(double lambda, double poisson, int cells);

}  // namespace periporo::verification
