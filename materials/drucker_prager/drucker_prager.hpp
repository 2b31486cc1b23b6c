// Finite-strain Drucker-Prager plasticity with cohesion softening (paper eqs. 6-8,
// 16-22; docs/theory.md 4): F = Fe Fp, Hencky elasticity in principal logarithmic strains,
// trial b^e = f b^e_n f^T with f = F_{n+1} F_n^-1, return map on the cone or apex,
// b^e update on the trial axes, P = tau F^-T. Plane strain and 3D: where F, the previous F
// and b^e are block diagonal (plane strain, F33 = 1, or loading along fixed axes) the
// update runs on the in-plane 2 x 2 block and the 33 entry (docs/theory.md 4.6), else on
// the 3 x 3 tensors.
#pragma once

#include "materials/drucker_prager/drucker_prager_parameters.hpp"

namespace periporo::drucker_prager {

// Per-point state: b^e (6 components xx yy zz xy yz xz), zeta, plastic volumetric
// strain ln J^p, yielded flag of the last step, the initial b^e_0 (identity unless an
// initial stress was set: plastic strains are reported relative to it, docs/theory.md
// 4.5), and the factor on the strength of a spatially variable soil (1 unless set,
// docs/theory.md 6.5).
enum StateSlot : Size {
  be_xx, be_yy, be_zz, be_xy, be_yz, be_xz, zeta, volumetric, yielded,
  be0_xx, be0_yy, be0_zz, be0_xy, be0_yz, be0_xz, strength, state_slots
};

class DruckerPrager final : public ConstitutiveModel {
 public:
  explicit DruckerPrager(const periporo::Parameters& p);
  static periporo::ParameterSchema schema() { return drucker_prager::schema(); }
  static const char* summary();

  ElasticModuli elastic_moduli() const override { return parameters_.elastic; }
  std::vector<StateVariable> state_layout() const override;
  void initialize_state(double* state, Size count) const override;
  std::string set_initial_stress(double* state, const Mat3& kirchhoff) const override;
  std::string set_strength_factor(double* state, double factor) const override;
  void re_reference_state(double* state, Size count) const override;
  void update_stress(const StressUpdate& batch) const override;
  bool stored_energy(const StressUpdate& batch, double* energy) const override;
  void yielding_indicator(const StressUpdate& batch, double* indicator) const override;
  std::vector<StateVariable> output_fields() const override;
  void evaluate_output(const StressUpdate& batch, std::size_t field, double* values) const override;

  const Parameters& parameters() const { return parameters_; }

 private:
  Parameters parameters_;
};

}  // namespace periporo::drucker_prager
