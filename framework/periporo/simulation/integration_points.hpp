// The integration points that carry a material's state (the points, or on bonds the
// bonds), visited for a selection of points: how the set-up writes an initial stress or a
// strength variability into the states.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;
struct MaterialBinding;

// visit(material, state of the integration point, its reference position: the point, or
// the bond's midpoint) returns an empty string, or a complaint.
using IntegrationPointVisit = std::function<std::string(const MaterialBinding&, double* state, const Vec3& X)>;

// Visits the integration points of the listed points: a point's own, or on bonds every
// bond whose ends of that material are all listed. Stops at the first complaint and
// returns it naming the material and the place; on several ranks the first in the global
// order of the points, reported by rank 0 (the others learn that there was one).
std::string visit_integration_points(Model& m, const std::vector<Index>& points, const IntegrationPointVisit& visit);

}  // namespace periporo
