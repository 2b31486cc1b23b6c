// Runs examples/shear_bands/shear_bands.xml in-process at a given spacing (same horizon
// ratio; platen layers kept 2 horizons thick, pressure layers one point thick) and
// stabilisation coefficient, recording the
// loading curve, and analyses the result. Used by the coarse test and the study program.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "examples/shear_bands/band_analysis.hpp"
#include "examples/shear_bands/bifurcation.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_builder.hpp"

namespace periporo::shear_bands {

struct RunResult {
  double spacing = 0, stabilization = 0, wall_seconds = 0;
  Size points = 0;
  std::vector<LoadPoint> curve;
  Report report;     // at the end of the run
  Report formation;  // at platen displacement `formation_displacement` (bands just formed)
};

inline std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// The continuum prediction for the scene's material (bifurcation.hpp): the biaxial path
// under the scene's 0.1 MPa confinement to an axial log strain of -0.2 in `steps` steps.
inline std::vector<BiaxialSample> scene_biaxial_localization(long steps) {
  Registry registry = Registry::with_builtins();
  PluginLoader plugins({PERIPORO_TEST_PLUGIN_DIR});
  const Scene scene = build_scene_from_file(
      std::filesystem::path(PERIPORO_SOURCE_DIR) / "examples/shear_bands/shear_bands.xml", registry, plugins, {});
  return biaxial_localization(*scene.simulation->model.materials.front().model, 1e5, -0.2, steps);
}

// The scene's text with its <stabilization> replaced by a <correspondence> element of
// these attributes (the bond-associated formulation takes no stabilisation).
inline std::string scene_with_formulation(const std::filesystem::path& file, const std::string& attributes) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const auto begin = xml.find("<stabilization");
  if (begin == std::string::npos) throw std::runtime_error(file.string() + " has no <stabilization>");
  const auto end = xml.find("/>", begin);
  return xml.replace(begin, end + 2 - begin, "<correspondence " + attributes + "/>");
}

// formulation: "point" (with the stabilisation arguments) or the attributes of a
// <correspondence> element (e.g. type="bond_associated"), which ignore them.
inline RunResult run_example(double spacing, double stabilization, double end_time, bool analyse_result = true,
                             double yielding_factor = 1, const std::string& modulus = "elastic",
                             double formation_displacement = 0.25, const std::string& formulation = "point") {
  Registry registry = Registry::with_builtins();
  PluginLoader plugins({PERIPORO_TEST_PLUGIN_DIR});
  const double layer = 2 * 3.015 * spacing;
  const bool point = formulation == "point";
  SceneOptions options;
  if (point)
    options.overrides = {"stabilization.coefficient=" + number(stabilization),
                         "stabilization.yielding_factor=" + number(yielding_factor),
                         "stabilization.modulus=" + modulus};
  options.overrides.insert(options.overrides.end(), {"discretization.spacing=" + number(spacing),
                       "integrator.end_time=" + number(end_time),
                       "bodies/body[specimen]/box.lower=0 " + number(-layer),
                       "bodies/body[specimen]/box.upper=1 " + number(2 + layer),
                       // the confining pressure acts on exactly one column of points
                       "regions/region[left_side]/box.upper=" + number(spacing) + " 2",
                       "regions/region[right_side]/box.lower=" + number(1 - spacing) + " 0"});
  const auto file = std::filesystem::path(PERIPORO_SOURCE_DIR) / "examples/shear_bands/shear_bands.xml";
  Scene scene = point ? build_scene_from_file(file, registry, plugins, options)
                      : build_scene_from_text(scene_with_formulation(file, formulation), file.string(), registry,
                                              plugins, options);
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  std::vector<Index> top;
  for (Size i = 0; i < m.point_count(); ++i)
    if (m.reference_position[2 * i + 1] > 2.0) top.push_back(static_cast<Index>(i));
  RunResult result;
  result.spacing = spacing;
  result.stabilization = point ? stabilization : 0.0;
  result.points = m.point_count();
  const TemporaryDirectory scratch("periporo_shear_bands");
  const auto& dir = scratch.path();
  const auto start = std::chrono::steady_clock::now();
  bool formed = false;
  sim.run(dir, [&](const Progress& p) {
    if (p.step % 25 != 0 && p.step != p.total_steps) return;
    const double u = -m.displacement[2 * top.front() + 1];
    result.curve.push_back({u, -m.reaction_force(top).y()});
    if (analyse_result && u >= formation_displacement && !formed) {
      result.formation = analyse(m, result.curve, 1.0, 2.0);
      formed = true;
    }
  });
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (analyse_result) {
    // The objective form: dP:dF carries initial-stress terms that are positive in a band
    // sheared under confinement (docs/examples/shear_bands.md).
    const auto it = m.extra_fields.find("second_order_work_objective");
    result.report = analyse(m, result.curve, 1.0, 2.0, it == m.extra_fields.end() ? nullptr : &it->second.values);
  }
  return result;
}

}  // namespace periporo::shear_bands
