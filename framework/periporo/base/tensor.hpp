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

}  // namespace periporo
