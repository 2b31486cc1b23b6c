// Plane-strain kinematics of an isotropic finite-strain update (docs/theory.md 4.6, eq. 4.4).
// When F and b^e have no out-of-plane shear (F13 = F23 = F31 = F32 = 0, b13 = b23 = 0),
// every tensor of the update is block diagonal: an in-plane 2x2 block and its 33 entry.
// An isotropic function of a symmetric 2x2 tensor b, with eigenvalues m +- r, then needs
// no eigenvectors:
//   g(b) = (g_0 + g_1)/2 1 + (g_0 - g_1)/2 N,   N = (b - m 1) / r,
// N the reflection whose +1 axis is b's major axis. Against the 3x3 update this replaces
// the eigenvectors (two square roots and a division) by one division, and the 3x3
// products by 2x2 ones; the result is the same to round-off (tested against the 3x3
// update in tests/verification/test_drucker_prager.cpp). The Drucker-Prager material takes
// the trial itself (f, f b^e f^T, its principal values and axes) for 16 points at a time,
// vectorised: materials/drucker_prager/plane_strain_trials.hpp.
#pragma once

#include <cmath>

#include "periporo/base/types.hpp"

namespace periporo::plane_strain {

// A block-diagonal symmetric tensor: its in-plane block and its 33 entry.
struct Symmetric {
  double xx = 0, yy = 0, xy = 0, zz = 0;
};

// A block-diagonal (not necessarily symmetric) tensor.
struct Block {
  Eigen::Matrix2d in_plane;
  double zz;
};

inline bool is_block_diagonal(const Mat3& A) { return A(0, 2) == 0 && A(1, 2) == 0 && A(2, 0) == 0 && A(2, 1) == 0; }

// Principal values of b, major in-plane first, then the 33 entry, and b's axes as the
// reflection N = [[cos 2theta, sin 2theta], [sin 2theta, -cos 2theta]].
struct Principal {
  Vec3 values;
  double cos_2theta = 1, sin_2theta = 0;
};

// sum g_A n_A (x) n_A on the axes of `axes`.
inline Symmetric assemble(const Vec3& g, const Principal& axes) {
  const double mean = 0.5 * (g[0] + g[1]), half_diff = 0.5 * (g[0] - g[1]);
  return {mean + half_diff * axes.cos_2theta, mean - half_diff * axes.cos_2theta, half_diff * axes.sin_2theta, g[2]};
}

// The first Piola-Kirchhoff stress P = tau F^-T of a Kirchhoff stress tau.
inline Mat3 first_piola(const Symmetric& tau, const Block& F) {
  Eigen::Matrix2d t;
  t << tau.xx, tau.xy, tau.xy, tau.yy;
  Mat3 P = Mat3::Zero();
  P.topLeftCorner<2, 2>() = t * F.in_plane.inverse().transpose();
  P(2, 2) = tau.zz / F.zz;
  return P;
}

}  // namespace periporo::plane_strain
