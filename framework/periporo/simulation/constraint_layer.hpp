// Is a prescribed-motion layer thick enough? A layer point bonded to the body sends it a
// force built from its own family (point formulation) or from its neighbours' families
// too (bond-associated), so those families must be complete: the layer must be 2 (3)
// horizons thick (docs/theory.md 6.1; one horizon gave a 23 % reaction error).
#pragma once

#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// The points of layer `held` (1 for a point that the condition holds) that the formulation
// reaches from the body (points that no condition holds, `free`), whose family is cut on
// the side away from the body. The measure is the family's relative first moment
// g_i = sum_j w xi / sum_j w |xi| (zero for a complete family on a regular lattice, a few
// per cent on an irregular one), against the mean g of the body points it is reached
// from: a layer point is cut on the far side if its g exceeds theirs by 0.15 towards
// the body, or if theirs (above 0.1) points towards the body too (a layer thinner than
// a horizon). Body points cut across that direction lie along a free side of the body
// (a platen's corner): their shared cut is left out.
struct ThinLayer {
  std::vector<Index> points;  // cut on the far side
  Size reached = 0;           // layer points the body reaches
  // Worth a warning: more than isolated points (an irregular lattice leaves a few).
  bool is_thin() const { return points.size() >= 2 && 10 * points.size() >= reached; }
};
ThinLayer thin_layer_points(const Model& m, const std::vector<char>& held, const std::vector<char>& free);

}  // namespace periporo
