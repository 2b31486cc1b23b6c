// Finite-strain Hencky elasticity: tau = K ln J 1 + 2 mu dev(ln V), P = tau F^-T.
// Exactly objective (tau depends on b = F F^T only), so rigid rotations give zero stress.
// An initial (in-situ) stress is held as the left Cauchy-Green tensor b_0 of the elastic
// strain that produces it (docs/theory.md 6.4), and b = F b_0 F^T; the current b is kept
// too, so that re-referencing (F = 1 from then on) keeps the stress: b_0 <- b.
#include <Eigen/LU>

#include "materials/elastic/elastic_materials.hpp"
#include "periporo/base/multiversion.hpp"
#include "periporo/base/tensor.hpp"
#include "periporo/constitutive/hencky.hpp"

namespace periporo::elastic {

namespace {

// State: b_0 then b, each as xx yy zz xy yz xz.
constexpr Size kInitial = 0, kCurrent = 6;

PERIPORO_MULTIVERSION void hencky_stress(const StressUpdate& batch, const ElasticModuli& moduli) {
  for (Size k = 0; k < batch.count; ++k) {
    const Index i = batch.points[k];
    double* s = batch.state + k * batch.state_stride;
    const Mat3& F = batch.F_new[i];
    const Mat3 b = F * load_symmetric(s + kInitial) * F.transpose();
    store_symmetric(b, s + kCurrent);
    const hencky::Principal pr = hencky::decompose(b);
    const Mat3 tau = hencky::assemble(hencky::principal_kirchhoff(pr.log_strain, moduli), pr.axes);
    batch.P[i] = tau * F.inverse().transpose();
  }
}

}  // namespace

const char* HenckyElastic::summary() {
  return "Finite-strain isotropic Hencky elasticity (the elastic part of the plasticity "
         "models); objective under large rotations; takes an initial stress.";
}

std::vector<StateVariable> HenckyElastic::state_layout() const {
  return {{"initial_left_cauchy_green", 6, "b_0 of the initial stress (xx yy zz xy yz xz; identity if none)"},
          {"left_cauchy_green", 6, "b = F b_0 F^T of the last update"}};
}

void HenckyElastic::initialize_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k)
    for (Size part : {kInitial, kCurrent}) store_symmetric(Mat3::Identity(), state + k * 12 + part);
}

// b_0 of the elastic strain that carries tau_0 (hencky::strain_of_stress).
std::string HenckyElastic::set_initial_stress(double* state, const Mat3& kirchhoff) const {
  const Mat3 b0 = hencky::strain_of_stress(kirchhoff, moduli_).left_cauchy_green();
  store_symmetric(b0, state + kInitial);
  store_symmetric(b0, state + kCurrent);
  return {};
}

void HenckyElastic::re_reference_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k)
    for (Size c = 0; c < 6; ++c) state[k * 12 + kInitial + c] = state[k * 12 + kCurrent + c];
}

void HenckyElastic::update_stress(const StressUpdate& batch) const { hencky_stress(batch, moduli_); }

bool HenckyElastic::stored_energy(const StressUpdate& batch, double* energy) const {
  for (Size k = 0; k < batch.count; ++k) {
    const Mat3& F = batch.F_new[batch.points[k]];
    const Mat3 b = F * load_symmetric(batch.state + k * batch.state_stride + kInitial) * F.transpose();
    energy[k] = hencky::energy(hencky::decompose(b).log_strain, moduli_);
  }
  return true;
}

}  // namespace periporo::elastic
