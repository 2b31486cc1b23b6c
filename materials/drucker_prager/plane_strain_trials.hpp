// The elastic trial of the plane-strain update (docs/theory.md 4.6) for a run of
// integration points at once, in structure-of-arrays form, so that the compiler
// vectorises it across the points: every point takes the same arithmetic up to the
// elastic check, and most points of a run stop there. Per point, in plane strain:
//   f = F F_old^-1 (in-plane block, and f33 = F33 / F33_old),
//   trial b^e = f b^e f^T, its principal values m +- r and b33, and its axes as
//   cos 2theta = (bxx - byy) / (2 r), sin 2theta = bxy / r,
//   eps_A = ln(lambda_A) / 2, tau_A = K eps_v + 2 mu (eps_A - eps_v / 3),
//   the cone check F = q + a1 p - a2 c(zeta) <= tolerance (return_map.hpp),
//   and P = tau F^-T of the trial stress, which is the answer where the check passes.
// The points outside the cone take the return (return_map.cpp) one by one, from the
// trial computed here. The trial is the plane-strain update of docs/theory.md 4.6
// (eq. 4.4, periporo/constitutive/plane_strain.hpp) written out per entry; it agrees with
// the general 3x3 update to round-off (tests/verification/test_drucker_prager.cpp).
//
// (One step of the Sainte-Monique slide updates 142 592 bond pairs; before this, half of
// its step was this update, and its three logarithms were library calls: docs/performance.md.)
#pragma once

#include <cmath>

#include "materials/drucker_prager/drucker_prager.hpp"
#include "materials/drucker_prager/return_map.hpp"
#include "periporo/base/multiversion.hpp"
#include "periporo/base/vectorizable_log.hpp"

namespace periporo::drucker_prager {

// Points per run: two AVX-512 vectors. The arrays (about 5 kB) stay in the L1 cache.
constexpr Size trial_lanes = 16;

// In-plane block entries of a 2x2 tensor A: xx = A00, xy = A01, yx = A10, yy = A11, then A33.
enum BlockEntry : Size { xx, xy, yx, yy, zz, block_entries };

struct PlaneTrials {
  // Input, loaded per lane (identity for lanes without a point).
  double F[block_entries][trial_lanes];      // F at the step's end
  double F_old[block_entries][trial_lanes];  // F at its start
  double be[4][trial_lanes];                 // b^e: xx, yy, xy, zz
  double zeta[trial_lanes];
  double c0[trial_lanes], cr[trial_lanes], h[trial_lanes];  // the cohesion law, times the strength factor

  // Output.
  double trial[4][trial_lanes];  // trial b^e: xx, yy, xy, zz
  double values[3][trial_lanes];  // its principal values, major in-plane first, then b33
  double cos_2theta[trial_lanes], sin_2theta[trial_lanes];
  double log_strain[3][trial_lanes];
  double tau[3][trial_lanes];  // principal trial Kirchhoff stress
  double mean[trial_lanes], q_squared[trial_lanes];
  double P[block_entries][trial_lanes];  // P = tau F^-T of the trial stress
  // 1 or 0 (doubles, not bools: one element width keeps the loop in full-width vectors).
  double regular[trial_lanes];  // principal values positive and finite (else: the general update)
  double inside[trial_lanes];   // the trial stress lies inside the cone
};

// Lane l from a point (F, F_old and b^e block diagonal: plane_strain::is_block_diagonal).
PERIPORO_ALWAYS_INLINE void load_lane(PlaneTrials& t, Size l, const Mat3& F, const Mat3& F_old, const double* s,
                                      const Parameters& p) {
  const Mat3* from[2] = {&F, &F_old};
  double(*to[2])[trial_lanes] = {t.F, t.F_old};
  for (int m = 0; m < 2; ++m) {
    const Mat3& A = *from[m];
    to[m][xx][l] = A(0, 0), to[m][xy][l] = A(0, 1), to[m][yx][l] = A(1, 0), to[m][yy][l] = A(1, 1);
    to[m][zz][l] = A(2, 2);
  }
  t.be[0][l] = s[be_xx], t.be[1][l] = s[be_yy], t.be[2][l] = s[be_xy], t.be[3][l] = s[be_zz];
  t.zeta[l] = s[zeta];
  const double factor = s[strength];  // as Parameters::with_strength_factor scales the law
  t.c0[l] = factor * p.c0, t.cr[l] = factor * p.cr, t.h[l] = factor * p.h;
}

// A lane without a point: F = F_old = b^e = 1, which keeps its arithmetic finite.
PERIPORO_ALWAYS_INLINE void load_identity(PlaneTrials& t, Size l, const Parameters& p) {
  for (double(*A)[trial_lanes] : {t.F, t.F_old}) {
    A[xx][l] = A[yy][l] = A[zz][l] = 1.0;
    A[xy][l] = A[yx][l] = 0.0;
  }
  t.be[0][l] = t.be[1][l] = t.be[3][l] = 1.0;
  t.be[2][l] = 0.0;
  t.zeta[l] = 0.0;
  t.c0[l] = p.c0, t.cr[l] = p.cr, t.h[l] = p.h;
}

// The trial of every lane. One loop without calls or branches, which the compiler turns
// into vector instructions (the selects become blends).
PERIPORO_ALWAYS_INLINE void compute_trials(PlaneTrials& t, const Parameters& p) {
  const double K = p.elastic.bulk, mu = p.elastic.shear;
  for (Size l = 0; l < trial_lanes; ++l) {
    // f = F F_old^-1, F_old^-1 = adj(F_old) / det F_old (as Eigen inverts a 2x2).
    const double inverse_det = 1.0 / (t.F_old[xx][l] * t.F_old[yy][l] - t.F_old[xy][l] * t.F_old[yx][l]);
    const double o00 = t.F_old[yy][l] * inverse_det, o01 = -t.F_old[xy][l] * inverse_det;
    const double o10 = -t.F_old[yx][l] * inverse_det, o11 = t.F_old[xx][l] * inverse_det;
    const double f00 = t.F[xx][l] * o00 + t.F[xy][l] * o10, f01 = t.F[xx][l] * o01 + t.F[xy][l] * o11;
    const double f10 = t.F[yx][l] * o00 + t.F[yy][l] * o10, f11 = t.F[yx][l] * o01 + t.F[yy][l] * o11;
    const double f33 = t.F[zz][l] / t.F_old[zz][l];

    // trial b^e = f b^e f^T, symmetrised.
    const double b00 = t.be[0][l], b11 = t.be[1][l], b01 = t.be[2][l];
    const double a00 = f00 * b00 + f01 * b01, a01 = f00 * b01 + f01 * b11;
    const double a10 = f10 * b00 + f11 * b01, a11 = f10 * b01 + f11 * b11;
    const double bxx = a00 * f00 + a01 * f01, byy = a10 * f10 + a11 * f11;
    const double bxy = 0.5 * ((a00 * f10 + a01 * f11) + (a10 * f00 + a11 * f01));
    const double bzz = f33 * f33 * t.be[3][l];
    t.trial[0][l] = bxx, t.trial[1][l] = byy, t.trial[2][l] = bxy, t.trial[3][l] = bzz;

    // Principal values m +- r and b33; the axes as the reflection N = (b - m 1) / r.
    const double m = 0.5 * (bxx + byy), half_diff = 0.5 * (bxx - byy);
    const double r = std::sqrt(half_diff * half_diff + bxy * bxy);
    const double major = m + r, minor = m - r;
    const double inverse_r = 1.0 / (r > 0 ? r : 1.0);
    const double c2 = r > 0 ? half_diff * inverse_r : 1.0, s2 = r > 0 ? bxy * inverse_r : 0.0;
    t.values[0][l] = major, t.values[1][l] = minor, t.values[2][l] = bzz;
    t.cos_2theta[l] = c2, t.sin_2theta[l] = s2;
    const bool regular = is_log_regular(minor) & is_log_regular(major) & is_log_regular(bzz);
    t.regular[l] = regular ? 1.0 : 0.0;

    // Log strains and the trial Kirchhoff stress (hencky::principal_kirchhoff).
    const double e0 = 0.5 * vectorizable_log(regular ? major : 1.0);
    const double e1 = 0.5 * vectorizable_log(regular ? minor : 1.0);
    const double e2 = 0.5 * vectorizable_log(regular ? bzz : 1.0);
    t.log_strain[0][l] = e0, t.log_strain[1][l] = e1, t.log_strain[2][l] = e2;
    const double ev = e0 + e1 + e2, volumetric_part = K * ev - 2.0 * mu * ev * (1.0 / 3.0);
    const double tau0 = volumetric_part + 2.0 * mu * e0, tau1 = volumetric_part + 2.0 * mu * e1,
                 tau2 = volumetric_part + 2.0 * mu * e2;
    t.tau[0][l] = tau0, t.tau[1][l] = tau1, t.tau[2][l] = tau2;

    // The cone check (return_map): p, q^2 and the cohesion c(zeta) of the lane's law.
    const double mean = (tau0 + tau1 + tau2) * (1.0 / 3.0);
    const double d0 = tau0 - mean, d1 = tau1 - mean, d2 = tau2 - mean;
    const double q_squared = 1.5 * (d0 * d0 + d1 * d1 + d2 * d2);
    const double softened = t.c0[l] + t.h[l] * t.zeta[l];
    const double c = (t.h[l] < 0) & (softened < t.cr[l]) ? t.cr[l] : softened;
    t.mean[l] = mean, t.q_squared[l] = q_squared;
    t.inside[l] = inside_cone(q_squared, mean, c, p) ? 1.0 : 0.0;

    // P = tau F^-T of the trial stress, tau assembled on the axes (plane_strain::assemble).
    const double tau_mean = 0.5 * (tau0 + tau1), tau_half_diff = 0.5 * (tau0 - tau1);
    const double txx = tau_mean + tau_half_diff * c2, tyy = tau_mean - tau_half_diff * c2, txy = tau_half_diff * s2;
    const double inverse_det_F = 1.0 / (t.F[xx][l] * t.F[yy][l] - t.F[xy][l] * t.F[yx][l]);
    const double g00 = t.F[yy][l] * inverse_det_F, g01 = -t.F[yx][l] * inverse_det_F;  // F^-T
    const double g10 = -t.F[xy][l] * inverse_det_F, g11 = t.F[xx][l] * inverse_det_F;
    t.P[xx][l] = txx * g00 + txy * g10, t.P[xy][l] = txx * g01 + txy * g11;
    t.P[yx][l] = txy * g00 + tyy * g10, t.P[yy][l] = txy * g01 + tyy * g11;
    t.P[zz][l] = tau2 / t.F[zz][l];
  }
}

}  // namespace periporo::drucker_prager
