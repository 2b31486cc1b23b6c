#include "periporo/mechanics/bond_associated_force.hpp"

#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

// Stresses conjugate to F_b (first) and to Fbar (second) of one integration point.
// The share a of the volume change from the ends is held fixed over the step (3.7a).
template <int D>
std::pair<Mat<D>, Mat<D>> conjugate_stresses(const Mat<D>& P, const BondKinematics<D>& k, double share) {
  if (share == 0.0) return {P, Mat<D>::Zero()};
  // F* = phi F_b, phi = (Jbar/J_b)^(a/D): dpsi = phi P:dF_b + (a phi/D)(P:F_b)(Fbar^-T:dFbar - F_b^-T:dF_b).
  const double phi = volume_factor<D>(k.average.determinant() / k.bond.determinant(), share);
  const double work = share * (P.array() * k.bond.array()).sum() / D;  // a (P:F_b)/D
  return {phi * (P - work * k.bond.inverse().transpose()), phi * work * k.average.inverse().transpose()};
}

// The bond alone: with share 0 the conjugate stress is P itself and only the reference
// bond vector is needed, not the gradients.
template <int D>
BondKinematics<D> reference_bond(const Model& m, Size p) {
  const auto& b = m.bond_integration;
  BondKinematics<D> k;
  k.xi = vec_at<D>(m.reference_position.data(), b.second[p]) - vec_at<D>(m.reference_position.data(), b.first[p]);
  return k;
}

// A_p and t_p of every pair.
template <int D>
void pair_terms(Model& m, BondVolume volume) {
  auto& b = m.bond_integration;
  b.pair_stress.resize(b.pair_count() * D * D);  // every pair writes its own entries
  b.pair_force.resize(b.pair_count() * D);
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      // A pair that takes no volume change from its ends (share 0: the bond's own volume,
      // or a pair where the clay does not yield) needs only its reference bond.
      const double share = volume_share(b, p, volume);
      const BondKinematics<D> k = share == 0.0 ? reference_bond<D>(m, p) : bond_kinematics<D>(m, p);
      const double xi2 = k.xi.squaredNorm();
      const Mat<D> transverse = Mat<D>::Identity() - k.xi * k.xi.transpose() / xi2;
      Mat<D> A = Mat<D>::Zero();
      Vec<D> t = Vec<D>::Zero();
      for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q) {
        const double c = b.weight[q];
        if (c == 0.0) continue;  // a broken bond: its F was frozen, its stress does not act
        const auto [to_bond, to_average] =
            conjugate_stresses<D>(b.piola_stress[q].template topLeftCorner<D, D>(), k, share);
        A.noalias() += c * (to_bond * transverse + to_average);
        t.noalias() += (c / xi2) * (to_bond * k.xi);
      }
      mat_at<D>(b.pair_stress.data(), p) = A;
      vec_at<D>(b.pair_force.data(), p) = t;
    }
  });
}

// Q_i = S_i K_i^-1 / V_i into the bond operator.
template <int D>
void point_terms(Model& m) {
  auto& b = m.bond_integration;
  const auto& bonds = m.bonds;
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      Mat<D> S = Mat<D>::Zero();
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e)
        S.noalias() += mat_at<D>(b.pair_stress.data(), b.pair_of[e]);
      mat_at<D>(m.bond_operator.data(), i) =
          (0.5 / m.volume[i]) * S * mat_at<D>(m.shape_tensor_inverse.data(), i);
    }
  });
}

// L_i = sum_j w (Q_i + Q_j) xi + sum of the direct pair forces of i's bonds / V_i, in
// one pass over i's bonds (gather form: bitwise the same for any number of threads).
template <int D>
void force_density(Model& m) {
  const auto& b = m.bond_integration;
  const auto& bonds = m.bonds;
  const double* X = m.reference_position.data();
  const double* Q = m.bond_operator.data();
  // The owned points only (see compute_force_density of the point formulation).
  const Size first = m.decomposition.owned_begin;
  parallel_for_chunks(m.decomposition.owned_count(), [&](Size begin, Size end) {
    for (Size i = first + begin; i < first + end; ++i) {
      const Vec<D> Xi = vec_at<D>(X, i);
      Vec<D> operator_sum = Vec<D>::Zero(), xi_sum = Vec<D>::Zero(), direct = Vec<D>::Zero();
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) {
        const Index j = bonds.neighbor[e];
        const Vec<D> xi = bonds.weight[e] * (vec_at<D>(X, j) - Xi);
        operator_sum.noalias() += mat_at<D>(Q, j) * xi;
        xi_sum += xi;
        const Size p = b.pair_of[e];
        const Vec<D> t = vec_at<D>(b.pair_force.data(), p);
        if (b.first[p] == i) direct += t;
        else direct -= t;
      }
      vec_at<D>(m.force_density.data(), i) = mat_at<D>(Q, i) * xi_sum + operator_sum + direct / m.volume[i];
    }
  });
}

template <int D>
void force(Model& m, BondVolume volume) {
  pair_terms<D>(m, volume);
  point_terms<D>(m);
  force_density<D>(m);
}

}  // namespace

void compute_bond_associated_force(Model& m, BondVolume volume) {
  m.dimension == 2 ? force<2>(m, volume) : force<3>(m, volume);
}

void compute_family_average_stress(Model& m) {
  const auto& b = m.bond_integration;
  const auto& bonds = m.bonds;
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      Mat3 P = Mat3::Zero();
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e)
        P.noalias() += bonds.weight[e] * b.piola_stress[b.ip_of[e]];
      const double n = b.family_volume[i];
      m.piola_stress[i] = n > 0 ? Mat3(P / n) : Mat3::Zero();
    }
  });
}

}  // namespace periporo
