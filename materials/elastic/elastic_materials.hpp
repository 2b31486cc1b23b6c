// The elastic materials of the `elastic` plugin.
#pragma once

#include "periporo/base/parameters.hpp"
#include "periporo/interfaces/constitutive_model.hpp"

namespace periporo::elastic {

class HenckyElastic final : public ConstitutiveModel {
 public:
  explicit HenckyElastic(const Parameters& p);
  static ParameterSchema schema();
  static const char* summary();
  ElasticModuli elastic_moduli() const override { return moduli_; }
  void update_stress(const StressUpdate& batch) const override;
  bool stored_energy(const StressUpdate& batch, double* energy) const override;

 private:
  ElasticModuli moduli_;
};

class LinearElastic final : public ConstitutiveModel {
 public:
  explicit LinearElastic(const Parameters& p);
  static ParameterSchema schema();
  static const char* summary();
  ElasticModuli elastic_moduli() const override { return moduli_; }
  void update_stress(const StressUpdate& batch) const override;
  bool stored_energy(const StressUpdate& batch, double* energy) const override;

 private:
  ElasticModuli moduli_;
};

}  // namespace periporo::elastic
