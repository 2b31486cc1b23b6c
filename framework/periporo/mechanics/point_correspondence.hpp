// The point formulation (paper eqs. 4-9, docs/theory.md 2): one deformation gradient
// and one stress per point; the zero-energy modes of the correspondence force are held
// by the penalty of <stabilization>.
#pragma once

#include "periporo/base/parameters.hpp"
#include "periporo/interfaces/correspondence_formulation.hpp"

namespace periporo {

class PointCorrespondence : public CorrespondenceFormulation {
 public:
  PointCorrespondence() = default;
  explicit PointCorrespondence(const Parameters&) {}
  static ParameterSchema schema() { return {}; }
  static const char* summary();

  bool on_bonds() const override { return false; }
  bool uses_stabilization() const override { return true; }
  void prepare(Model& m) const override;
  void compute_kinematics(Model& m) const override;
  void compute_force(Model& m) const override;
};

}  // namespace periporo
