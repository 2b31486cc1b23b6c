#include "periporo/mechanics/shape_tensor.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <atomic>
#include <sstream>

#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

template <int D>
Mat<D> shape_tensor(const Model& m, Size i) {
  const auto& bonds = m.bonds;
  const double* X = m.reference_position.data();
  const Vec<D> Xi = vec_at<D>(X, i);
  Mat<D> K = Mat<D>::Zero();
  for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
    const Vec<D> xi = vec_at<D>(X, bonds.neighbor[b]) - Xi;
    K.noalias() += bonds.weight[b] * xi * xi.transpose();
  }
  return K;
}

template <int D>
std::vector<double> compute(Model& m, std::vector<Size>* singular) {
  const Size n = m.point_count();
  std::vector<double> weighted_volume(n);
  std::vector<char> bad(n, 0);
  std::atomic<Size> first_bad{n};
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      const Mat<D> K = shape_tensor<D>(m, i);
      weighted_volume[i] = K.trace();
      // Reciprocal condition estimate from the eigenvalues of the symmetric K.
      Eigen::SelfAdjointEigenSolver<Mat<D>> eig(K, Eigen::EigenvaluesOnly);
      const double lo = eig.eigenvalues()(0), hi = eig.eigenvalues()(D - 1);
      if (!(lo > 1e-10 * hi) || !(hi > 0)) {
        bad[i] = 1;
        mat_at<D>(m.shape_tensor_inverse.data(), i) = Mat<D>::Zero();
        record_lowest(first_bad, i);
        continue;
      }
      mat_at<D>(m.shape_tensor_inverse.data(), i) = K.inverse();
    }
  });
  if (singular) {
    singular->clear();
    for (Size i = 0; i < n; ++i)
      if (bad[i]) singular->push_back(i);
    return weighted_volume;
  }
  if (first_bad.load() < n) {
    const Size i = first_bad.load();
    std::ostringstream msg;
    msg << "point " << m.global_id(i) << " at (";
    for (int d = 0; d < D; ++d) msg << (d ? ", " : "") << m.reference_position[D * i + d];
    msg << ") has a singular shape tensor (" << (m.bonds.offset[i + 1] - m.bonds.offset[i])
        << " bonds): it needs bonds in " << D
        << " independent directions; check the geometry near this point or the horizon";
    throw InputError(msg.str());
  }
  return weighted_volume;
}

}  // namespace

std::vector<double> compute_shape_tensors(Model& model) {
  return model.dimension == 2 ? compute<2>(model, nullptr) : compute<3>(model, nullptr);
}

std::vector<double> compute_shape_tensors(Model& model, std::vector<Size>& singular) {
  return model.dimension == 2 ? compute<2>(model, &singular) : compute<3>(model, &singular);
}

}  // namespace periporo
