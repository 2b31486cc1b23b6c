// The discrete body: points (structure of arrays), bonds, materials, boundary
// conditions, and the force computation of one step. It knows no concrete material,
// boundary condition or file format.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "periporo/base/types.hpp"
#include "periporo/discretization/bond_families.hpp"
#include "periporo/discretization/bond_integration.hpp"
#include "periporo/distributed/decomposition.hpp"
#include "periporo/interfaces/boundary_condition.hpp"
#include "periporo/interfaces/constitutive_model.hpp"
#include "periporo/interfaces/correspondence_formulation.hpp"
#include "periporo/interfaces/coupled_field.hpp"

namespace periporo {

// One material of the scene with the points it owns and their state block.
struct MaterialBinding {
  std::string name;
  std::unique_ptr<ConstitutiveModel> model;
  double density = 0;
  ElasticModuli moduli;
  std::vector<Index> points;  // global indices, increasing
  // Where the material is evaluated, set by the formulation: its points (indices into
  // the point arrays F, P) or its bonds (indices into BondIntegration's F, P).
  std::vector<Index> integration_points;
  std::vector<double> state;  // state_stride values per integration point, in their order
  Size state_stride = 0;
};

// A per-point field added by a module (for instance a pore pressure). It appears in
// outputs under its name. A `state` field is part of the model's state: the step
// snapshot restores it after a failed step and checkpoints keep it.
struct ExtraField {
  int components = 1;
  std::vector<double> values;  // components per point
  std::string doc;
  bool state = false;
};

// Running totals for the energy balance; only kept when an output asks for them.
struct EnergyLedger {
  bool enabled = false;
  double external_work = 0;  // work of body forces, tractions and support reactions
  double dissipated = 0;     // energy removed by the integrator's damping (>= 0)
  std::vector<double> previous_external_force;  // per dof, force per volume at the last step
};

// The stabilisation of the correspondence force (docs/theory.md 2.2):
// T = omega P K^-1 xi + G omega z, with G_i = coefficient * modulus / m_i.
// With yielding_factor < 1, G_i is scaled by 1 - (1 - yielding_factor) y_i each step,
// y_i in [0, 1] the material's yielding indicator after its stress update.
struct Stabilization {
  double coefficient = 0;      // C_s; 0 switches the term off
  double yielding_factor = 1;  // factor on G_i where the material yields
  // Which modulus G_i scales with: elastic, C_s 9K/m_i (3D) or C_s 4(lambda + mu)/m_i
  // (plane strain); shear, the same for lambda = 0: 6 mu/m_i, 4 mu/m_i; split, the shear
  // value on all of z plus the difference to the elastic value on the bond-length
  // mismatch |Y| - |F xi| (Model::stabilization_stretch_ratio, mechanics/force_state.cpp).
  enum class Modulus { elastic, shear, split };
  Modulus modulus = Modulus::elastic;
};

// Optional bond failure (mechanics/bond_failure.hpp): critical stretch s_c; 0: off.
// Bonds also break when a scene event removes points (an excavation, a block eroded
// away): removal tells the set-up that the bonds may change during the run.
struct BondFailure {
  double critical_stretch = 0;
  bool removal = false;
};

class Model {
 public:
  // -- configuration --
  int dimension = 2;
  double spacing = 0;  // dx
  double horizon = 0;  // delta
  // A point whose J or RMS principal stretch sqrt(|F|^2 / 3) leaves [1/b, b] stops the run
  // as unstable (b = deformation_bound; 0: only J <= 0 does). Set by the integrator.
  double deformation_bound = 0;
  // Leave the point stress P_i of a formulation on bonds (a family average, for outputs
  // only) to refresh_point_stress(): the Simulation sets it while it steps and refreshes
  // before each write. Off by default: every force computation brings P_i up to date.
  bool defer_point_stress = false;
  Stabilization stabilization;
  BondFailure bond_failure;
  Size broken_bonds = 0;       // bond directions broken so far
  std::vector<char> detached;  // with bond failure: points left without a usable family
  // Points taken out of the body by an event (mechanics/bond_failure.hpp remove_points):
  // no bonds, no force, no motion; contact and the landslide measures' ground profile
  // and front skip them. Empty until an event removes some.
  std::vector<char> removed;

  // -- per point, `dimension` components each --
  std::vector<double> reference_position;  // X
  std::vector<double> position;            // x = X + u
  std::vector<double> displacement;        // u
  std::vector<double> velocity;            // v
  std::vector<double> acceleration;        // a
  std::vector<double> force_density;       // L, internal force per reference volume
  std::vector<double> body_force;          // b, external force per reference volume
  std::vector<double> damping_force;       // d, numerical damping force per volume (empty
                                           // unless the integrator uses local damping)
  // -- per point, scalars --
  std::vector<double> volume;    // reference cell volume (dx^2 per unit thickness in 2D)
  std::vector<double> density;   // rho
  std::vector<int> material_of;  // index into `materials`
  // -- per point, tensors --
  std::vector<double> shape_tensor_inverse;      // K^-1, D*D each
  std::vector<double> stabilization_modulus;     // G_i, this step
  std::vector<double> elastic_stabilization_modulus;  // G_i of the elastic material
  // With the split modulus: r_i, the extra penalty on the bond-length mismatch is
  // r_i G^e_i (r = lambda/mu in plane strain, 1.5 lambda/mu in 3D); empty otherwise.
  std::vector<double> stabilization_stretch_ratio;
  std::vector<double> reference_weighted_volume;      // m_i = sum_j w |xi|^2 (in G_i)
  std::vector<Mat3> deformation_gradient;        // F at the current step
  std::vector<Mat3> previous_deformation_gradient;
  std::vector<Mat3> piola_stress;                // P
  std::vector<double> bond_operator;             // scratch: P K^-1 - G F (D*D each)

  BondFamilies bonds;
  BondWeightRule bond_weight_rule;  // how `bonds` were weighed (influence, partial volume)
  // The correspondence formulation (point when none is set before prepare()) and, for
  // the bond-associated one, the bonds' integration points.
  std::unique_ptr<const CorrespondenceFormulation> formulation;
  BondIntegration bond_integration;
  std::vector<MaterialBinding> materials;
  std::vector<std::unique_ptr<BoundaryCondition>> boundaries;
  std::vector<std::string> boundary_names;  // parallel to boundaries; "" when unnamed
  std::map<std::string, ExtraField> extra_fields;
  // Coupled fields (interfaces/coupled_field.hpp), advanced in compute_internal_force.
  std::vector<std::unique_ptr<CoupledField>> fields;
  EnergyLedger energy;

  double time = 0;
  long step = 0;

  // Which points this rank owns and which it holds as ghosts (distributed/decomposition.hpp).
  // One rank owning all points unless the scene was built for a distributed run.
  Decomposition decomposition;

  Size point_count() const { return volume.size(); }
  // Sum over the owned points of every rank, bitwise the same for any number of threads
  // and ranks (distributed/reproducible_sum.hpp). Collective.
  double sum_over_points(const std::function<double(Size)>& term) const;
  // The owned points' global id (for messages: the point a one-rank run would name).
  Index global_id(Size i) const { return decomposition.global_id[i]; }
  // Copies the owners' values into the ghosts of a per-point field (collective; nothing on
  // one rank).
  void exchange_ghosts(std::vector<double>& field, int components);

  // Allocates every per-point array for n points (reference positions must be set).
  void allocate(Size n);
  // Shape tensors, the formulation's integration points, stabilisation moduli, F = 1 and
  // the material states (after bonds).
  void prepare();
  bool on_bonds() const { return formulation && formulation->on_bonds(); }
  // Whether bond weights may change during the run (bond failure or a removal event):
  // then checkpoints keep them and the formulations re-derive what depends on them.
  bool bonds_can_break() const { return bond_failure.critical_stretch > 0 || bond_failure.removal; }
  bool is_removed(Size i) const { return !removed.empty() && removed[i]; }
  // Sets the stabilisation and recomputes G_i (and r_i) from the current reference
  // weighted volumes (detached points keep G = 0): at set-up and after re-referencing.
  void set_stabilization(const Stabilization& s);

  // F from the current positions, the stress update, and the internal force density L.
  void compute_internal_force(double dt);
  // P_i from the integration points' stresses (see defer_point_stress).
  void refresh_point_stress();
  // The stress update (every material on its own points, then the coupled fields' part),
  // for F already computed.
  void update_stress(double dt);
  // The coupled fields: advanced over dt (after the kinematics; nothing for dt = 0), and
  // their coefficients after the reference changed.
  void advance_fields(double dt);
  void prepare_fields();
  // G_i from the elastic value and the materials' yielding indicators (only when
  // stabilization.yielding_factor < 1).
  void update_stabilization_moduli();
  // Per integration point (bond formulation: one per bond and material; else one per
  // point), the materials' yielding indicator of the current state, in [0, 1].
  void integration_point_yielding(std::vector<double>& indicator);
  // b from the force-applying boundary conditions at time t.
  void compute_body_force(double t);
  // a = (L + b + d) / rho, then the prescribed components.
  void assemble_acceleration(double t);
  // x = X + u for every point.
  void update_positions();

  // Removes the boundary conditions of that name (a scene event); false if there is none.
  // The body force is recomputed by the next compute_body_force.
  bool remove_boundary(const std::string& name);

  // Total kinetic energy, stored (material + stabilisation) energy.
  double kinetic_energy() const;
  double stored_energy() const;
  double stabilization_energy() const;
  // Force that the supports exert on these points, sum of (rho a - L - b - d) V
  // (zero contribution from free components).
  Vec3 reaction_force(const std::vector<Index>& points) const;
  // Sum of value(i) over the owned points of a region (all ranks, reproducibly), and the
  // number of its points over all ranks. Collective.
  Vec3 region_sum(const std::vector<Index>& points, const std::function<Vec3(Index)>& value) const;
  Size region_size(const std::vector<Index>& points) const;
  // A batch covering all integration points of material `m` (read-only use: outputs,
  // energy); with the point formulation these are its points. Buffers filled from it
  // need integration_points.size() entries: for values per point use material_output.
  StressUpdate material_batch(Size material) const;
  // Output field `field` of material `material` per point, written into out[i] for the
  // material's points (out has point_count() entries); on bonds, the family average
  // sum_j w_ij v_ij / n_i.
  void material_output(Size material, std::size_t field, std::vector<double>& out) const;
  // Reference position of integration point q of material `material` (a point, or the
  // midpoint of a bond).
  Vec3 integration_point_position(Size material, Size q) const;
  // Support reaction per volume on one degree of freedom.
  double reaction_density(Size dof) const;
  Vec3 point_vector(const std::vector<double>& field, Index i) const;

 private:
  void classify_boundaries();
  bool has_force_boundaries_ = false;
  bool has_motion_boundaries_ = false;
};

}  // namespace periporo
