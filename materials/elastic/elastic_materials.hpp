// The elastic materials of the `elastic` plugin.
#pragma once

#include "periporo/base/parameters.hpp"
#include "periporo/constitutive/elastic_moduli.hpp"
#include "periporo/interfaces/constitutive_model.hpp"

namespace periporo::elastic {

// Shared part: isotropic constants from (K, G) or (E, nu), and their schema.
class IsotropicElastic : public ConstitutiveModel {
 public:
  explicit IsotropicElastic(const Parameters& p) : moduli_(elastic_moduli_from(p)) {}
  static ParameterSchema schema() { return elastic_moduli_schema(); }
  ElasticModuli elastic_moduli() const override { return moduli_; }

 protected:
  ElasticModuli moduli_;
};

class HenckyElastic final : public IsotropicElastic {
 public:
  using IsotropicElastic::IsotropicElastic;
  static const char* summary();
  std::vector<StateVariable> state_layout() const override;
  void initialize_state(double* state, Size count) const override;
  std::string set_initial_stress(double* state, const Mat3& kirchhoff) const override;
  void re_reference_state(double* state, Size count) const override;
  void update_stress(const StressUpdate& batch) const override;
  bool stored_energy(const StressUpdate& batch, double* energy) const override;
};

class LinearElastic final : public IsotropicElastic {
 public:
  using IsotropicElastic::IsotropicElastic;
  static const char* summary();
  std::vector<StateVariable> state_layout() const override;
  std::string set_initial_stress(double* state, const Mat3& kirchhoff) const override;
  void re_reference_state(double* state, Size count) const override;
  void update_stress(const StressUpdate& batch) const override;
  bool stored_energy(const StressUpdate& batch, double* energy) const override;
};

}  // namespace periporo::elastic
