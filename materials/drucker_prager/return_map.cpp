#include "materials/drucker_prager/return_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "periporo/constitutive/hencky.hpp"

namespace periporo::drucker_prager {

namespace {

// Plastic multiplier of the return to the cone with the deviatoric direction frozen at
// the trial value; the consistency equation is piecewise linear in the multiplier.
double cone_multiplier(const Trial& t, double zeta, const Parameters& p) {
  const double K = p.elastic.bulk, mu = p.elastic.shear;
  const double c = p.cohesion(zeta);
  const double f = t.q + p.a1 * t.p - p.a2 * c;
  const double dc = p.cohesion_slope(c);
  const double dg = f / (3 * mu + K * p.a1 * p.a3 + p.a2 * dc);
  if (dc < 0 && zeta + dg > p.residual_zeta())  // the floor is crossed in this step
    return (t.q + p.a1 * t.p - p.a2 * p.cr) / (3 * mu + K * p.a1 * p.a3);
  return dg;
}

// With a rate-dependent strength the consistency equation
//   g(dg) = q_tr - 3 mu dg + a1 (p_tr - K a3 dg) - a2 c(zeta + dg) R(dg, dt) = 0
// is no longer piecewise linear. g(0) = F_tr > 0; g decreases while
// 3 mu + K a1 a3 + a2 h R > 0 (checked at set-up up to ten decades). The root lies below
// dg_max = q_tr / (3 mu), where q would vanish, and below the rate-independent root
// (where g <= 0, since R >= 1: a stronger material flows less). Newton from there in
// x = ln dg. Above the reference rate R is linear in x, so
//   d2g/dx2 = -e^x (3 mu + K a1 a3 + a2 h (R + 2 eta / ln 10)) < 0
// within the set-up check's margin (R up to 1 + 10 eta), and below it R = 1: g is concave
// in x, and from the right of the root Newton stays to its right and converges
// monotonically. In dg itself g is convex (the log), and the first step from the right
// overshoots below zero: about 17 evaluations a return instead of about 7, measured on
// the Sainte-Monique slide (docs/theory.md 4.3b). Kept inside a shrinking bracket
// (bisection where a step leaves it: c has a kink at the floor). Returns a negative
// value when g(dg_max) > 0: no point of the cone is reached (apex).
struct Consistency {
  double value, slope;
};

double rate_dependent_cone_multiplier(const Trial& t, double zeta, const Parameters& p, double dt) {
  const double K = p.elastic.bulk, mu = p.elastic.shear;
  const auto g = [&](double dg) {
    const double c = p.cohesion(zeta + dg), R = p.rate_factor(dg, dt);
    const double dc = p.cohesion_slope(c);
    const double dR = R > 1 ? p.eta / (std::log(10.0) * dg) : 0.0;
    return Consistency{t.q - 3 * mu * dg + p.a1 * (t.p - K * p.a3 * dg) - p.a2 * c * R,
                       -3 * mu - K * p.a1 * p.a3 - p.a2 * (dc * R + c * dR)};
  };
  const double dg_max = t.q / (3 * mu);
  if (g(dg_max).value > 0) return -1.0;
  double low = 0, high = std::min(dg_max, std::max(cone_multiplier(t, zeta, p), 0.0));
  if (!(high > 0)) return 0.0;  // F_tr within round-off of zero
  double dg = high;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Consistency at = g(dg);
    if (at.value == 0) return dg;
    (at.value > 0 ? low : high) = dg;
    // dg / dx = dg, so Newton's step in x is -g / (g' dg).
    double next = at.slope < 0 ? dg * std::exp(-at.value / (at.slope * dg)) : 0.5 * (low + high);
    if (std::abs(next - dg) <= 4 * std::numeric_limits<double>::epsilon() * dg) return next;
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (high - low <= 1e-15 * dg_max) return next;
    dg = next;
  }
  return dg;
}

ReturnResult cone_return(const Vec3& eps, const Trial& t, double dg, const Parameters& p) {
  const Vec3 direction = t.s / t.s.norm();
  ReturnResult r;
  r.kind = Return::cone;
  r.plastic_multiplier = dg;
  r.plastic_volumetric = p.a3 * dg;
  r.elastic_log_strain = eps - dg * (std::sqrt(1.5) * direction + Vec3::Constant(p.a3 / 3));
  const double p_new = t.p - p.elastic.bulk * p.a3 * dg;
  const double q_new = t.q - 3 * p.elastic.shear * dg;
  r.kirchhoff = Vec3::Constant(p_new) + (q_new / t.q) * t.s;
  return r;
}

// Apex (variant A): the whole trial deviator becomes plastic, zeta grows by q_tr/(3 mu),
// and the mean stress sits at the apex of the softened cone, p = a2 c / a1.
ReturnResult apex_return(const Trial& t, double zeta, const Parameters& p, double dt) {
  ReturnResult r;
  r.kind = Return::apex;
  r.plastic_multiplier = t.q / (3 * p.elastic.shear);
  // With a1 = 0 the cone is a cylinder: its "apex" is the axis, at the trial pressure
  // (reached only when the cohesion has softened to zero).
  const double c = p.cohesion(zeta + r.plastic_multiplier) * p.rate_factor(r.plastic_multiplier, dt);
  const double p_new = p.a1 > 0 ? p.a2 * c / p.a1 : t.p;
  r.plastic_volumetric = (t.p - p_new) / p.elastic.bulk;
  r.elastic_log_strain = Vec3::Constant(p_new / (3 * p.elastic.bulk));
  r.kirchhoff = Vec3::Constant(p_new);
  return r;
}

}  // namespace

ReturnResult plastic_return(const Vec3& eps, const Trial& t, double zeta, const Parameters& p, double dt) {
  if (t.q > 0) {
    if (p.rate_dependent() && dt > 0) {
      const double dg = rate_dependent_cone_multiplier(t, zeta, p, dt);
      if (dg >= 0) return cone_return(eps, t, dg, p);
    } else {
      const double dg = cone_multiplier(t, zeta, p);
      if (t.q - 3 * p.elastic.shear * dg >= 0) return cone_return(eps, t, dg, p);
    }
  }
  return apex_return(t, zeta, p, dt);
}

}  // namespace periporo::drucker_prager
