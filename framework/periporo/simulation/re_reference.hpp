// Re-referencing (docs/theory.md 6.4, step 3): after an equilibration stage the deformed
// configuration becomes the new reference. X <- x, u = v = a = 0, F = 1, shape tensors
// and stabilisation moduli recomputed from the new X; each material keeps the stress
// encoded in its state (Drucker-Prager: b^e) and moves its own reference for reported
// plastic strains. The bond families, influence weights and partial volumes are kept
// (they were chosen for the original lattice: the equilibration strains are small).
// Not carried over: the stabilisation force of the old reference (z = 0 afterwards), so
// a body at rest feels a small imbalance (5.5e-4 g in the geostatic column test; the
// Sainte-Monique layer, whose equilibrium leans more on the penalty, bounced by ~0.3 m).
// A stage calls it with re_reference="true"; checkpoints store the moved reference.
#pragma once

namespace periporo {

class Model;

// Returns the largest |x - X| moved into the reference, in units of the spacing (a
// caller can refuse to re-reference a body that has deformed by a large fraction of dx).
double re_reference(Model& m);

}  // namespace periporo
