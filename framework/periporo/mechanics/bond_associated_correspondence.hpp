// The bond-associated formulation (docs/theory.md 3): every bond carries its own
// deformation gradient, stress and material state (discretization/bond_integration.hpp),
// and the force is the exact derivative of the bonds' energy. It has no zero-energy
// modes and takes no penalty, so plastic mechanisms are resisted by the material alone.
#pragma once

#include "periporo/base/error.hpp"
#include "periporo/base/parameters.hpp"
#include "periporo/interfaces/correspondence_formulation.hpp"
#include "periporo/mechanics/bond_deformation_gradient.hpp"

namespace periporo {

class BondAssociatedCorrespondence : public CorrespondenceFormulation {
 public:
  enum class Weights { shares, consistent };
  // breitzman_dayal: the ends' average gradient with the bond's own stretch (theory 3.1);
  // sub_family: the least-squares gradient over the pair's common neighbours, with the
  // bond's own stretch (theory 3.8).
  enum class Gradient { breitzman_dayal, sub_family };
  explicit BondAssociatedCorrespondence(BondVolume volume = BondVolume::bond, Weights weights = Weights::shares,
                                        Gradient gradient = Gradient::breitzman_dayal)
      : volume_(volume), weights_(weights), gradient_(gradient) {}
  explicit BondAssociatedCorrespondence(const Parameters& p);
  static ParameterSchema schema();
  static const char* summary();

  bool on_bonds() const override { return true; }
  bool uses_stabilization() const override { return false; }
  bool volume_share_varies(const Model& m) const override;
  void prepare(Model& m) const override;
  void bonds_changed(Model& m) const override;
  void reference_changed(Model& m) const override;
  void compute_kinematics(Model& m) const override;
  void compute_force(Model& m) const override;
  void compute_point_stress(Model& m) const override;

 private:
  static BondVolume bond_volume(const std::string& name);  // the choice "volume"
  void make_weights(Model& m) const;
  void make_sub_families(Model& m) const;

  BondVolume volume_;
  Weights weights_;
  Gradient gradient_;
  SourceLocation where_;  // of <correspondence>, for the refusals that need the whole scene
};

}  // namespace periporo
