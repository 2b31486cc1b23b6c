// The verification problems of docs/theory.md 8 with analytic answers. Each
// problem builds its scene through the public scene path (XML text, the same as
// `periporo run`), runs it and compares one measured quantity with the analytic value.
// Used by the study program (benchmarks/verification/verification_study.cpp) and the
// fast ctest subset (tests/verification/test_verification_problems.cpp).
#pragma once

#include <functional>
#include <map>
#include <string>

#include "periporo/base/types.hpp"

#include "periporo/scene/scene_builder.hpp"

namespace periporo::verification {

// One discretisation of a problem. `resolution` is the number of lattice spacings
// across the problem's characteristic length (stated by each problem).
struct Case {
  double resolution = 8;
  double ratio = 3.015;               // m = delta / dx
  std::string influence = "constant";
  // point (with the C_s penalty), bond_associated or bond_associated_points (the
  // selective variant: volume change from the points); the last two take no C_s.
  std::string formulation = "point";
  double stabilization = 0.5;         // C_s
  double yielding_factor = 1;         // factor on C_s where the material yields
  double jitter = 0;                  // fraction of dx
  double poisson = 0.3;
  double safety = 0.5;                // time step = safety x stable estimate
  bool soil_strength_footing = false;  // strip footing: footing points of the soil's material
};

struct Outcome {
  std::string problem;
  std::string measure;  // what `computed` and `analytic` are
  double computed = 0, analytic = 0;
  double error = 0;     // relative, as defined by the problem
  Size points = 0, bonds = 0;
  long steps = 0;
  double wall_seconds = 0;  // set-up and run
  bool converged = true;    // false: the run ended at its step limit or went unstable
  std::string note;
};

// Cantilever (7.7): plane strain, L = 10 h, end shear P, clamp by a 2-delta layer;
// Timoshenko tip deflection. resolution = points through the depth h.
Outcome cantilever(const Case& c);
// Thick-walled cylinder (7.8), full annulus a = 1, b = 2, internal follower pressure.
// Lame: RMS error of sigma_r, sigma_theta over a + delta <= r <= b - delta, relative to
// p. resolution = points across the wall b - a.
Outcome lame_cylinder(const Case& c);
// Hill (7.8): von Mises (DP with a1 = 0) cylinder at p = 1.2 k; radius of the plastic
// zone against Hill's rho, error relative to b - a.
Outcome hill_cylinder(const Case& c);
// Prandtl strip footing (7.6), phi = 0, weightless, rough rigid footing of width B
// pushed 0.04 B: mean footing pressure at the end against (2 + pi) c.
// resolution = points across B.
Outcome strip_footing(const Case& c);
// Geostatic column (7.9): K0 initial stress, gravity, rollers; worst interior error of
// sigma_yy (relative to rho g H) after equilibration. resolution = points across the
// 1 m width (height 10 m).
Outcome geostatic_column(const Case& c);
// P-wave speed in a laterally constrained strip (7.4), smooth pulse of standard
// deviation 0.5 m; relative speed error. resolution = points per 0.5 m.
Outcome wave_speed(const Case& c);

// -- helpers shared by the problems --

// Replaces each {key} of `text` by its value.
std::string substitute(std::string text, const std::map<std::string, std::string>& values);
std::string number(double v);
// Centroid (weighted by v_x^2) of a right-moving pulse: the points with X > x0.
double pulse_centroid(const Model& m, double x0);
// Builds a scene from XML text; plugins load from the build tree. The registry and the
// loaded plugins live for the whole process.
Scene build_scene(const std::string& xml, const std::string& name);
// Runs `sim` (initialised) with its integrator until `measure` changes by less than tol (relative to
// its size) over `window` steps, twice in a row, or max_steps. Returns the steps taken;
// `converged` is set false at the step limit.
long relax(Simulation& sim, const std::function<double()>& measure, double tol, long window, long max_steps,
           bool& converged);

// The problems by name, for the study program.
const std::map<std::string, std::function<Outcome(const Case&)>>& problems();

}  // namespace periporo::verification
