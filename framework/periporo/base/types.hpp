// Basic numeric types shared by every layer of periporo.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>  // determinant() and inverse() of the small fixed-size tensors
#include <cstddef>
#include <cstdint>

namespace periporo {

using Index = std::uint32_t;  // point index; 4 bytes keep the bond list compact
using Size = std::size_t;

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Flat per-point storage of a D-vector or a DxD tensor (column-major), mapped in the
// kernels with Eigen::Map so that the dimension stays a template parameter there.
template <int D>
inline Eigen::Map<Vec<D>> vec_at(double* data, Size i) {
  return Eigen::Map<Vec<D>>(data + D * i);
}
template <int D>
inline Eigen::Map<const Vec<D>> vec_at(const double* data, Size i) {
  return Eigen::Map<const Vec<D>>(data + D * i);
}
template <int D>
inline Eigen::Map<Mat<D>> mat_at(double* data, Size i) {
  return Eigen::Map<Mat<D>>(data + D * D * i);
}
template <int D>
inline Eigen::Map<const Mat<D>> mat_at(const double* data, Size i) {
  return Eigen::Map<const Mat<D>>(data + D * D * i);
}

}  // namespace periporo
