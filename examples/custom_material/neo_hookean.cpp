// A compressible neo-Hookean material as a periporo plugin, written outside the source
// tree: tau = mu (b - 1) + lambda ln(J) 1, P = tau F^-T, with the Lame constants from K
// and G (or E and nu) through the core's shared elastic-constant schema.
#include <cmath>

#include "periporo/constitutive/elastic_moduli.hpp"
#include "periporo/interfaces/constitutive_model.hpp"
#include "periporo/plugin/plugin_api.hpp"

namespace {

class NeoHookean final : public periporo::ConstitutiveModel {
 public:
  explicit NeoHookean(const periporo::Parameters& p) : moduli_(periporo::elastic_moduli_from(p)) {}

  // Parameters: the isotropic elastic constants; `name` and `density` are added by the core.
  static periporo::ParameterSchema schema() { return periporo::elastic_moduli_schema(); }
  static const char* summary() { return "Compressible neo-Hookean elasticity (example plugin)."; }

  periporo::ElasticModuli elastic_moduli() const override { return moduli_; }

  void update_stress(const periporo::StressUpdate& batch) const override {
    const double mu = moduli_.shear, lambda = moduli_.bulk - 2.0 * moduli_.shear / 3.0;
    for (periporo::Size k = 0; k < batch.count; ++k) {
      const periporo::Index i = batch.points[k];
      const periporo::Mat3& F = batch.F_new[i];
      const periporo::Mat3 I = periporo::Mat3::Identity();
      const periporo::Mat3 tau = mu * (F * F.transpose() - I) + lambda * std::log(F.determinant()) * I;
      batch.P[i] = tau * F.inverse().transpose();
    }
  }

 private:
  periporo::ElasticModuli moduli_;
};

void register_neo_hookean(periporo::Registry& registry) { registry.material.add<NeoHookean>("neo_hookean"); }

}  // namespace

PERIPORO_PLUGIN(register_neo_hookean)
