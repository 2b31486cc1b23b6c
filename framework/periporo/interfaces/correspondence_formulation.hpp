// Correspondence formulation: where the material is evaluated and how its stresses
// become the force density (docs/theory.md, sections 2 and 3). Two are built in:
// "point" (one deformation gradient and stress per point, with the zero-energy-mode
// penalty of <stabilization>) and "bond_associated" (one per bond, no penalty).
// The materials never know which: they update batches of integration points.
#pragma once

namespace periporo {

class Model;

class CorrespondenceFormulation {
 public:
  virtual ~CorrespondenceFormulation() = default;

  // Whether the materials are evaluated on bonds (BondIntegration) or at the points.
  virtual bool on_bonds() const = 0;
  // Whether <stabilization> applies (the point formulation's zero-energy-mode penalty).
  virtual bool uses_stabilization() const = 0;
  // Whether the share of an integration point's volume change that is taken from the
  // ends' gradients can change during a run, at fixed motion: bond-associated
  // volume="yielding" (it follows the material's state) and volume="points" with bond
  // failure (it follows the ends' damage). A coupled field that follows the volume must
  // then take the change at the step's share (theory 9.1).
  virtual bool volume_share_varies(const Model& /*m*/) const { return false; }

  // After the bonds, the shape tensors and the materials' points exist: builds the
  // integration points (Model::materials[k].integration_points).
  virtual void prepare(Model& m) const = 0;
  // The bonds' weights changed (bond failure, a restored checkpoint).
  virtual void bonds_changed(Model& /*m*/) const {}
  // The reference configuration moved (re-referencing): what was derived from it.
  virtual void reference_changed(Model& /*m*/) const {}
  // F at every integration point from the current positions (the previous F kept).
  virtual void compute_kinematics(Model& m) const = 0;
  // L from the stresses at the integration points.
  virtual void compute_force(Model& m) const = 0;
  // The point stress P_i of the outputs where the material is evaluated elsewhere (on
  // bonds: the family average of the bonds' P). Model::compute_internal_force calls it
  // unless Model::defer_point_stress is set.
  virtual void compute_point_stress(Model& /*m*/) const {}
};

}  // namespace periporo
