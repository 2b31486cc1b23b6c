#include "periporo/mechanics/bond_associated_force.hpp"

#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/mechanics/force_state.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

// Stresses conjugate to F_b (first) and to Fbar (second) of one integration point.
template <int D>
std::pair<Mat<D>, Mat<D>> conjugate_stresses(const Mat<D>& P, const BondKinematics<D>& k, BondVolume volume) {
  if (volume == BondVolume::bond) return {P, Mat<D>::Zero()};
  // F* = phi F_b, phi = (Jbar/J_b)^(1/D): dpsi = phi P:dF_b + (phi/D)(P:F_b)(Fbar^-T:dFbar - F_b^-T:dF_b).
  const double phi = std::pow(k.average.determinant() / k.bond.determinant(), 1.0 / D);
  const double work = (P.array() * k.bond.array()).sum() / D;  // (P:F_b)/D
  return {phi * (P - work * k.bond.inverse().transpose()), phi * work * k.average.inverse().transpose()};
}

// A_p and t_p of every pair.
template <int D>
void pair_terms(Model& m, BondVolume volume) {
  auto& b = m.bond_integration;
  b.pair_stress.resize(b.pair_count() * D * D);  // every pair writes its own entries
  b.pair_force.resize(b.pair_count() * D);
  parallel_for_chunks(b.pair_count(), [&](Size begin, Size end) {
    for (Size p = begin; p < end; ++p) {
      const BondKinematics<D> k = bond_kinematics<D>(m, p);
      const double xi2 = k.xi.squaredNorm();
      const Mat<D> transverse = Mat<D>::Identity() - k.xi * k.xi.transpose() / xi2;
      Mat<D> A = Mat<D>::Zero();
      Vec<D> t = Vec<D>::Zero();
      for (Size q = b.ip_offset[p]; q < b.ip_offset[p + 1]; ++q) {
        const double c = b.weight[q];
        if (c == 0.0) continue;  // a broken bond: its F was frozen, its stress does not act
        const auto [to_bond, to_average] =
            conjugate_stresses<D>(b.piola_stress[q].template topLeftCorner<D, D>(), k, volume);
        A.noalias() += c * (to_bond * transverse + to_average);
        t.noalias() += (c / xi2) * (to_bond * k.xi);
      }
      mat_at<D>(b.pair_stress.data(), p) = A;
      vec_at<D>(b.pair_force.data(), p) = t;
    }
  });
}

// Q_i = S_i K_i^-1 / V_i into the bond operator, and the family-averaged P_i.
template <int D>
void point_terms(Model& m) {
  auto& b = m.bond_integration;
  const auto& bonds = m.bonds;
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      Mat<D> S = Mat<D>::Zero();
      Mat3 P = Mat3::Zero();
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) {
        S.noalias() += mat_at<D>(b.pair_stress.data(), b.pair_of[e]);
        P.noalias() += bonds.weight[e] * b.piola_stress[b.ip_of[e]];
      }
      mat_at<D>(m.bond_operator.data(), i) =
          (0.5 / m.volume[i]) * S * mat_at<D>(m.shape_tensor_inverse.data(), i);
      const double n = b.family_volume[i];
      m.piola_stress[i] = n > 0 ? Mat3(P / n) : Mat3::Zero();
    }
  });
}

// L_i += sum of the direct pair forces of i's bonds / V_i.
template <int D>
void add_pair_forces(Model& m) {
  const auto& b = m.bond_integration;
  const auto& bonds = m.bonds;
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      Vec<D> sum = Vec<D>::Zero();
      for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) {
        const Size p = b.pair_of[e];
        const Vec<D> t = vec_at<D>(b.pair_force.data(), p);
        if (b.first[p] == i) sum += t;
        else sum -= t;
      }
      vec_at<D>(m.force_density.data(), i) += sum / m.volume[i];
    }
  });
}

template <int D>
void force(Model& m, BondVolume volume) {
  pair_terms<D>(m, volume);
  point_terms<D>(m);
  compute_force_density(m);  // sum_j w (Q_i + Q_j) xi (no stabilisation here)
  add_pair_forces<D>(m);
}

}  // namespace

void compute_bond_associated_force(Model& m, BondVolume volume) {
  m.dimension == 2 ? force<2>(m, volume) : force<3>(m, volume);
}

}  // namespace periporo
