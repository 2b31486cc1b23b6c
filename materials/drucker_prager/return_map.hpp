// The Drucker-Prager return map in principal logarithmic strains (docs/theory.md 4.2-4.3).
// For isotropic elasticity and yield function, the exponential-map update of b^e is
// additive in principal log strains on the trial axes, so the small-strain algorithm
// applies with strains -> log strains and stress -> Kirchhoff stress.
#pragma once

#include <cmath>

#include "materials/drucker_prager/drucker_prager_parameters.hpp"
#include "periporo/base/types.hpp"
#include "periporo/constitutive/hencky.hpp"

namespace periporo::drucker_prager {

enum class Return { elastic = 0, cone = 1, apex = 2 };

struct ReturnResult {
  Vec3 elastic_log_strain;  // principal, on the trial axes
  Vec3 kirchhoff;           // principal tau_A
  double plastic_multiplier = 0;      // increment of zeta
  double plastic_volumetric = 0;      // increment of ln J^p (positive = dilation)
  Return kind = Return::elastic;
};

// The trial state: principal Kirchhoff stress, its mean p, deviator s and q = sqrt(3/2) |s|.
struct Trial {
  Vec3 tau;
  double p, q;
  Vec3 s;
};

// The return from a trial state outside the cone: to the cone, or to its apex.
ReturnResult plastic_return(const Vec3& trial_log_strain, const Trial& t, double zeta, const Parameters& p, double dt);

// Whether the trial state lies inside the cone: F = q + a1 p - a2 c <= 1e-10 (q + |a1 p| +
// a2 c), a relative tolerance that keeps round-off (say, of a rotated state already on the
// cone) from producing spurious plastic flow. Compared in q^2, so that an elastic step
// takes no square root: q (1 - 1e-10) <= room = a2 c - a1 p + 1e-10 (|a1 p| + a2 c).
inline bool inside_cone(double q_squared, double mean, double c, const Parameters& p) {
  constexpr double tolerance = 1e-10, shrink = 1 - tolerance;
  const double room = p.a2 * c - p.a1 * mean + tolerance * (std::abs(p.a1 * mean) + p.a2 * c);
  return (room >= 0) & (q_squared * (shrink * shrink) <= room * room);  // & not &&: no branch
}

// dt: the step's duration, for a rate-dependent strength (0: no rate, R = 1). Inline, so
// that the elastic check (most steps of most integration points) is compiled into the
// material's update loop; it is one chain of dependent operations per integration point,
// so it multiplies by 1/3 instead of dividing and takes q's square root only past it.
inline ReturnResult return_map(const Vec3& trial_log_strain, double zeta, const Parameters& p, double dt = 0) {
  Trial t;
  t.tau = hencky::principal_kirchhoff(trial_log_strain, p.elastic);
  t.p = t.tau.sum() * (1.0 / 3.0);
  t.s = t.tau - Vec3::Constant(t.p);
  const double q_squared = 1.5 * t.s.squaredNorm();
  if (inside_cone(q_squared, t.p, p.cohesion(zeta), p)) {
    ReturnResult r;
    r.elastic_log_strain = trial_log_strain;
    r.kirchhoff = t.tau;
    return r;
  }
  t.q = std::sqrt(q_squared);
  return plastic_return(trial_log_strain, t, zeta, p, dt);
}

}  // namespace periporo::drucker_prager
