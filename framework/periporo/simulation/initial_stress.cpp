#include "periporo/simulation/initial_stress.hpp"

#include <algorithm>

#include "periporo/simulation/integration_points.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

double GeostaticStress::surface_height(double x) const {
  if (x <= surface.front().first) return surface.front().second;
  if (x >= surface.back().first) return surface.back().second;
  const auto upper = std::lower_bound(surface.begin(), surface.end(), x,
                                      [](const auto& p, double v) { return p.first < v; });
  const auto lower = upper - 1;
  const double s = (x - lower->first) / (upper->first - lower->first);
  return lower->second + s * (upper->second - lower->second);
}

Mat3 GeostaticStress::kirchhoff(const Vec3& X, double density, int dimension) const {
  const int vertical = dimension - 1;
  const double depth = std::max(0.0, surface_height(X[0]) - X[vertical]);
  const double sigma_v = -density * gravity * depth;
  const double pore_pressure = water_density * gravity * depth;
  // plane strain: sigma_zz = sigma_h too
  const double shift = effective ? pore_pressure : 0.0;  // sigma' = sigma + u 1
  Mat3 tau = Mat3::Identity() * (k0 * (sigma_v + pore_pressure) - pore_pressure + shift);
  tau(vertical, vertical) = sigma_v + shift;
  return tau;  // J = 1 in the in-situ reference: tau = sigma
}

std::string apply_initial_stress(Model& m, const std::vector<Index>& points, const InitialStressField& field) {
  return visit_integration_points(m, points, [&](const MaterialBinding& binding, double* state, const Vec3& X) {
    return binding.model->set_initial_stress(state, field(X, binding.density));
  });
}

}  // namespace periporo
