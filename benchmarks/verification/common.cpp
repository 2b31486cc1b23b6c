#include <cmath>
#include <sstream>

#include "periporo/base/registry.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/simulation/simulation.hpp"
#include "placeholders.hpp"
#include "problem.hpp"

namespace periporo::verification {

std::string substitute(std::string text, const std::map<std::string, std::string>& values) {
  return testing::substitute(std::move(text), values);
}

double pulse_centroid(const Model& m, double x0) {
  double sum = 0, moment = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double X = m.reference_position[2 * i];
    if (X <= x0) continue;
    const double w = m.velocity[2 * i] * m.velocity[2 * i];
    sum += w;
    moment += w * X;
  }
  return moment / sum;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

Scene build_scene(const std::string& xml, const std::string& name) {
  static Registry registry = Registry::with_builtins();
  static PluginLoader plugins({PERIPORO_TEST_PLUGIN_DIR});
  return build_scene_from_text(xml, name, registry, plugins);
}

long relax(Simulation& sim, const std::function<double()>& measure, double tol, long window, long max_steps,
           bool& converged) {
  Model& m = sim.model;
  double previous = measure();
  int quiet = 0;
  long steps = 0;
  converged = false;
  while (steps < max_steps) {
    for (long k = 0; k < window; ++k, ++steps) sim.integrator->step(m, sim.time_step);
    const double now = measure();
    quiet = std::abs(now - previous) <= tol * std::abs(now) ? quiet + 1 : 0;
    previous = now;
    if (quiet >= 2) {
      converged = true;
      break;
    }
  }
  return steps;
}

const std::map<std::string, std::function<Outcome(const Case&)>>& problems() {
  static const std::map<std::string, std::function<Outcome(const Case&)>> table = {
      {"cantilever", cantilever},         {"lame_cylinder", lame_cylinder},
      {"hill_cylinder", hill_cylinder},   {"strip_footing", strip_footing},
      {"geostatic_column", geostatic_column}, {"wave_speed", wave_speed}};
  return table;
}

}  // namespace periporo::verification
