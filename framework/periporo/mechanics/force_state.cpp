#include "periporo/mechanics/force_state.hpp"

#include "periporo/base/multiversion.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

template <int D>
void bond_operator(Model& m) {
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      const Mat<D> P = m.piola_stress[i].template topLeftCorner<D, D>();
      const Mat<D> F = m.deformation_gradient[i].template topLeftCorner<D, D>();
      mat_at<D>(m.bond_operator.data(), i) =
          P * mat_at<D>(m.shape_tensor_inverse.data(), i) - m.stabilization_modulus[i] * F;
    }
  });
}

// L for points [begin, end).
template <int D, bool Stabilized>
PERIPORO_ALWAYS_INLINE void force_chunk(Model& m, Size begin, Size end) {
  const auto& bonds = m.bonds;
  const double* X = m.reference_position.data();
  const double* x = m.position.data();
  const double* B = m.bond_operator.data();
  const double* G = m.stabilization_modulus.data();
  double* L = m.force_density.data();
  for (Size i = begin; i < end; ++i) {
    const Vec<D> Xi = vec_at<D>(X, i);
    const Vec<D> xi_pos = vec_at<D>(x, i);
    Vec<D> bond_sum = Vec<D>::Zero();     // sum_j w B_j xi
    Vec<D> xi_sum = Vec<D>::Zero();       // sum_j w xi
    Vec<D> stretch_sum = Vec<D>::Zero();  // sum_j w (G_i + G_j) Y
    for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
      const Index j = bonds.neighbor[b];
      const double w = bonds.weight[b];
      const Vec<D> xi = w * (vec_at<D>(X, j) - Xi);
      bond_sum.noalias() += mat_at<D>(B, j) * xi;
      xi_sum += xi;
      if constexpr (Stabilized) stretch_sum += (w * (G[i] + G[j])) * (vec_at<D>(x, j) - xi_pos);
    }
    Vec<D> Li = mat_at<D>(B, i) * xi_sum + bond_sum;
    if constexpr (Stabilized) Li += stretch_sum;
    vec_at<D>(L, i) = Li;
  }
}

PERIPORO_MULTIVERSION void force_chunk_2d(Model& m, Size begin, Size end) { force_chunk<2, false>(m, begin, end); }
PERIPORO_MULTIVERSION void force_chunk_3d(Model& m, Size begin, Size end) { force_chunk<3, false>(m, begin, end); }
PERIPORO_MULTIVERSION void stabilized_force_chunk_2d(Model& m, Size begin, Size end) {
  force_chunk<2, true>(m, begin, end);
}
PERIPORO_MULTIVERSION void stabilized_force_chunk_3d(Model& m, Size begin, Size end) {
  force_chunk<3, true>(m, begin, end);
}

}  // namespace

void compute_bond_operator(Model& model) {
  model.dimension == 2 ? bond_operator<2>(model) : bond_operator<3>(model);
}

void compute_force_density(Model& model) {
  const bool stabilized = model.stabilization.coefficient > 0;
  auto* chunk = model.dimension == 2 ? (stabilized ? stabilized_force_chunk_2d : force_chunk_2d)
                                     : (stabilized ? stabilized_force_chunk_3d : force_chunk_3d);
  parallel_for_chunks(model.point_count(), [&](Size begin, Size end) { chunk(model, begin, end); });
}

}  // namespace periporo
