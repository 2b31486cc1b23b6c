// Small-strain linear elasticity, for verification against classical solutions:
// sigma = lambda tr(eps) 1 + 2 mu eps with eps = sym(F - 1), used directly as P.
// Not objective: use it only for small displacements and rotations.
#include "materials/elastic/elastic_materials.hpp"

namespace periporo::elastic {

const char* LinearElastic::summary() {
  return "Small-strain linear elasticity (P = sigma(sym(F - 1))), for verification only.";
}

namespace {
Mat3 strain(const Mat3& F) { return 0.5 * (F + F.transpose()) - Mat3::Identity(); }
}  // namespace

void LinearElastic::update_stress(const StressUpdate& batch) const {
  const double lambda = moduli_.bulk - 2.0 * moduli_.shear / 3.0;
  for (Size k = 0; k < batch.count; ++k) {
    const Index i = batch.points[k];
    const Mat3 eps = strain(batch.F_new[i]);
    batch.P[i] = lambda * eps.trace() * Mat3::Identity() + 2.0 * moduli_.shear * eps;
  }
}

bool LinearElastic::stored_energy(const StressUpdate& batch, double* energy) const {
  const double lambda = moduli_.bulk - 2.0 * moduli_.shear / 3.0;
  for (Size k = 0; k < batch.count; ++k) {
    const Mat3 eps = strain(batch.F_new[batch.points[k]]);
    energy[k] = 0.5 * lambda * eps.trace() * eps.trace() + moduli_.shear * eps.squaredNorm();
  }
  return true;
}

}  // namespace periporo::elastic
