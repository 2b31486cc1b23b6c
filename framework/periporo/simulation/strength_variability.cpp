#include "periporo/simulation/strength_variability.hpp"

#include <cmath>
#include <string>

#include "periporo/simulation/integration_points.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

std::string apply_strength_variability(Model& m, const std::vector<Index>& points, const StrengthFactorField& factor) {
  return visit_integration_points(m, points, [&](const MaterialBinding& binding, double* state, const Vec3& X) {
    const double f = factor(X);
    if (!(f > 0) || !std::isfinite(f))
      return "the strength factor must be positive and finite, not " + std::to_string(f);
    return binding.model->set_strength_factor(state, f);
  });
}

}  // namespace periporo
