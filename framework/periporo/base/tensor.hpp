// Small tensor identities used in more than one place.
#pragma once

#include <Eigen/Geometry>

#include "periporo/base/types.hpp"

namespace periporo {

// Cofactor cof F = J F^-T, written with cross products of the columns (no division,
// defined for singular F): it maps reference area vectors to current ones (Nanson).
inline Mat3 cofactor(const Mat3& F) {
  Mat3 C;
  C.col(0) = F.col(1).cross(F.col(2));
  C.col(1) = F.col(2).cross(F.col(0));
  C.col(2) = F.col(0).cross(F.col(1));
  return C;
}

// A symmetric tensor stored as six values xx yy zz xy yz xz (material states).
inline Mat3 load_symmetric(const double* t) {
  Mat3 b;
  b << t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2];
  return b;
}
inline void store_symmetric(const Mat3& b, double* t) {
  t[0] = b(0, 0);
  t[1] = b(1, 1);
  t[2] = b(2, 2);
  t[3] = 0.5 * (b(0, 1) + b(1, 0));
  t[4] = 0.5 * (b(1, 2) + b(2, 1));
  t[5] = 0.5 * (b(0, 2) + b(2, 0));
}

}  // namespace periporo
