// Finite-strain Hencky elasticity: tau = K ln J 1 + 2 mu dev(ln V), P = tau F^-T.
// Exactly objective (tau depends on b = F F^T only), so rigid rotations give zero stress.
#include <Eigen/LU>

#include "materials/elastic/elastic_materials.hpp"
#include "periporo/base/multiversion.hpp"
#include "periporo/constitutive/hencky.hpp"

namespace periporo::elastic {

namespace {
PERIPORO_MULTIVERSION void hencky_stress(const StressUpdate& batch, const ElasticModuli& moduli) {
  for (Size k = 0; k < batch.count; ++k) {
    const Index i = batch.points[k];
    const Mat3& F = batch.F_new[i];
    const hencky::Principal pr = hencky::decompose(F * F.transpose());
    const Mat3 tau = hencky::assemble(hencky::principal_kirchhoff(pr.log_strain, moduli), pr.axes);
    batch.P[i] = tau * F.inverse().transpose();
  }
}
}  // namespace

const char* HenckyElastic::summary() {
  return "Finite-strain isotropic Hencky elasticity (the elastic part of the plasticity "
         "models); objective under large rotations.";
}

void HenckyElastic::update_stress(const StressUpdate& batch) const { hencky_stress(batch, moduli_); }

bool HenckyElastic::stored_energy(const StressUpdate& batch, double* energy) const {
  for (Size k = 0; k < batch.count; ++k) {
    const Mat3& F = batch.F_new[batch.points[k]];
    energy[k] = hencky::energy(hencky::decompose(F * F.transpose()).log_strain, moduli_);
  }
  return true;
}

}  // namespace periporo::elastic
