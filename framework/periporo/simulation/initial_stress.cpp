#include "periporo/simulation/initial_stress.hpp"

#include <algorithm>
#include <sstream>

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

Mat3 GeostaticStress::kirchhoff(const Model& m, Index point) const {
  const int D = m.dimension;
  const Vec3 X = m.point_vector(m.reference_position, point);
  const int vertical = D - 1;
  const double depth = std::max(0.0, surface_height(X[0]) - X[vertical]);
  const double sigma_v = -m.density[point] * gravity * depth;
  const double pore_pressure = water_density * gravity * depth;
  // plane strain: sigma_zz = sigma_h too
  Mat3 tau = Mat3::Identity() * (k0 * (sigma_v + pore_pressure) - pore_pressure);
  tau(vertical, vertical) = sigma_v;
  return tau;  // J = 1 in the in-situ reference: tau = sigma
}

std::string apply_initial_stress(Model& m, const std::vector<Index>& points, const GeostaticStress& field) {
  std::vector<char> wanted(m.point_count(), 0);
  for (const Index i : points) wanted[i] = 1;
  for (auto& binding : m.materials) {
    std::vector<Mat3> tau;
    std::vector<Size> slots;  // position of each selected point in the material's block
    for (Size k = 0; k < binding.points.size(); ++k) {
      const Index i = binding.points[k];
      if (!wanted[i]) continue;
      slots.push_back(k);
      tau.push_back(field.kirchhoff(m, i));
    }
    for (Size n = 0; n < slots.size(); ++n) {
      const std::string complaint =
          binding.model->set_initial_stress(binding.state.data() + slots[n] * binding.state_stride, tau[n]);
      if (!complaint.empty()) {
        const Index i = binding.points[slots[n]];
        std::ostringstream s;
        s << "material '" << binding.name << "' at point " << i << " (X = "
          << m.point_vector(m.reference_position, i).head(m.dimension).transpose() << "): " << complaint;
        return s.str();
      }
    }
  }
  return {};
}

}  // namespace periporo
