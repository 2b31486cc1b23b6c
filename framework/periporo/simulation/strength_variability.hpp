// Spatial variability of the strength (docs/theory.md 6.5): the strength of each
// integration point (a point, or a bond at its midpoint) scaled by a factor of its
// reference position, which its material encodes in its state
// (ConstitutiveModel::set_strength_factor).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// factor(X) at a reference position; it must be positive.
using StrengthFactorField = std::function<double(const Vec3& X)>;

// Scales the strength of the integration points of the listed points (selected as for an
// initial stress). Returns an empty string, or the first complaint naming the place: a
// factor that is not positive, or a material that has no strength to scale.
std::string apply_strength_variability(Model& m, const std::vector<Index>& points, const StrengthFactorField& factor);

}  // namespace periporo
