// Small-strain linear elasticity, for verification against classical solutions:
// sigma = sigma_0 + lambda tr(eps) 1 + 2 mu eps with eps = sym(F - 1), used directly as P.
// Not objective: use it only for small displacements and rotations.
// The initial stress sigma_0 (zero unless the scene gives one) is held in the state with
// the stress of the last update, so that re-referencing (eps = 0 from then on) keeps the
// stress: sigma_0 <- sigma.
#include "materials/elastic/elastic_materials.hpp"
#include "periporo/base/tensor.hpp"

namespace periporo::elastic {

namespace {
// State: sigma_0 then sigma, each as xx yy zz xy yz xz (the zero state is "no initial stress").
constexpr Size kInitial = 0, kCurrent = 6, kSlots = 12;

Mat3 strain(const Mat3& F) { return 0.5 * (F + F.transpose()) - Mat3::Identity(); }

Mat3 elastic_stress(const Mat3& eps, const ElasticModuli& e) {
  const double lambda = e.bulk - 2.0 * e.shear / 3.0;
  return lambda * eps.trace() * Mat3::Identity() + 2.0 * e.shear * eps;
}

// eps_0 = C^-1 : sigma_0, the elastic strain that carries the initial stress.
Mat3 initial_strain(const Mat3& sigma0, const ElasticModuli& e) {
  const double p0 = sigma0.trace() / 3.0;
  return (p0 / (3.0 * e.bulk)) * Mat3::Identity() + (sigma0 - p0 * Mat3::Identity()) / (2.0 * e.shear);
}
}  // namespace

const char* LinearElastic::summary() {
  return "Small-strain linear elasticity (P = sigma_0 + sigma(sym(F - 1))), for verification only; takes an "
         "initial stress.";
}

std::vector<StateVariable> LinearElastic::state_layout() const {
  return {{"initial_stress", 6, "sigma_0 (xx yy zz xy yz xz), Pa; zero if none"},
          {"stress", 6, "sigma of the last update (xx yy zz xy yz xz), Pa"}};
}

// Small strain: the Kirchhoff, Cauchy and Piola stresses coincide.
std::string LinearElastic::set_initial_stress(double* state, const Mat3& kirchhoff) const {
  const Mat3 sigma0 = 0.5 * (kirchhoff + kirchhoff.transpose());
  store_symmetric(sigma0, state + kInitial);
  store_symmetric(sigma0, state + kCurrent);
  return {};
}

void LinearElastic::re_reference_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k)
    for (Size c = 0; c < 6; ++c) state[k * kSlots + kInitial + c] = state[k * kSlots + kCurrent + c];
}

void LinearElastic::update_stress(const StressUpdate& batch) const {
  for (Size k = 0; k < batch.count; ++k) {
    const Index i = batch.points[k];
    double* s = batch.state + k * batch.state_stride;
    const Mat3 sigma = load_symmetric(s + kInitial) + elastic_stress(strain(batch.F_new[i]), moduli_);
    store_symmetric(sigma, s + kCurrent);
    batch.P[i] = sigma;
  }
}

// W = 1/2 (eps + eps_0) : C : (eps + eps_0), the energy of the whole elastic strain, so
// that dW/deps = sigma_0 + C : eps (with sigma_0 = 0: the classical 1/2 eps : C : eps).
bool LinearElastic::stored_energy(const StressUpdate& batch, double* energy) const {
  for (Size k = 0; k < batch.count; ++k) {
    const double* s = batch.state + k * batch.state_stride;
    const Mat3 eps = strain(batch.F_new[batch.points[k]]) + initial_strain(load_symmetric(s + kInitial), moduli_);
    energy[k] = 0.5 * (elastic_stress(eps, moduli_).cwiseProduct(eps)).sum();
  }
  return true;
}

}  // namespace periporo::elastic
