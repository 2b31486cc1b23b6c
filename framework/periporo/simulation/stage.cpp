#include "periporo/simulation/stage.hpp"

#include <cmath>

#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/mechanics/bond_failure.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

double out_of_balance_ratio(const Model& m) {
  const Size D = static_cast<Size>(m.dimension);
  const auto squared = [&](const std::vector<double>& f, Size i) {
    double s = 0;
    for (Size d = D * i; d < D * (i + 1); ++d) s += f[d] * f[d];
    return s * m.volume[i];
  };
  // L + b on the free degrees of freedom; the supported ones balance it with a force
  // the model does not store.
  std::vector<char> supported(m.force_density.size(), 0);
  for (const auto& bc : m.boundaries) bc->mark_supported(m, supported);
  const double residual = m.sum_over_points([&](Size i) {
    double s = 0;
    for (Size d = D * i; d < D * (i + 1); ++d) {
      const double r = supported[d] ? 0.0 : m.force_density[d] + m.body_force[d];
      s += r * r;
    }
    return s * m.volume[i];
  });
  double reference = m.sum_over_points([&](Size i) { return squared(m.body_force, i); });
  if (!(reference > 0)) reference = m.sum_over_points([&](Size i) { return squared(m.force_density, i); });
  return reference > 0 ? std::sqrt(residual / reference) : 0.0;
}

bool fire_due_events(std::vector<Event>& events, Model& m, double t, double dt) {
  bool any = false;
  for (auto& e : events) {
    if (e.fired || e.time > t + 1e-9 * dt) continue;
    if (!e.remove_region.empty()) {
      remove_points(m, e.points);
      m.formulation->bonds_changed(m);
      e.fired = true;
      any = true;
      continue;
    }
    if (!m.remove_boundary(e.remove_boundary))
      throw RunError(e.where + ": the event at t = " + std::to_string(e.time) + " s finds no boundary condition '" +
                     e.remove_boundary + "'");
    e.fired = true;
    any = true;
  }
  return any;
}

}  // namespace periporo
