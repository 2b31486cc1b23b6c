// Helpers for tests: build scenes through the same public path as `periporo run`
// (registry with the built-in modules, the elastic plugin loaded from the build tree).
#pragma once

#include <map>
#include <string>

#include "periporo/base/registry.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_builder.hpp"

namespace periporo::testing {

// Registry with built-ins; plugins load from the build tree's plugin folder only.
struct Environment {
  Registry registry = Registry::with_builtins();
  PluginLoader plugins{{PERIPORO_TEST_PLUGIN_DIR}};
  Scene build(const std::string& xml, const SceneOptions& options = {}) {
    return build_scene_from_text(xml, "test.xml", registry, plugins, options);
  }
};

// A rectangular (2D) or box (3D) block of one material; `extra` is inserted before
// </periporo> (regions, boundary conditions, outputs). Placeholders in {braces} of
// `values` replace the defaults below; {correspondence} (attributes of a <correspondence>
// element, e.g. type="bond_associated") replaces <stabilization>.
std::string block_scene(int dimension, const std::map<std::string, std::string>& values = {},
                        const std::string& extra = "");

// Two Hencky-elastic materials side by side, soft (K 1 MPa, mu 0.6 MPa) in x < 0.7 m and
// stiff (4x) beyond, on a jittered 2D lattice (dx 0.1 m) of 1.5 m x 1 m, with
// `correspondence` (a <correspondence> or <stabilization> element, with its newline).
std::string two_material_scene(const std::string& correspondence);

// A plane-strain column 1 m wide on a fixed base (the points below y = 0) with rollers on
// its sides, under gravity: the <region> elements "base" and "sides" (for inside
// <regions>) and the body force, fixed base and roller conditions (for inside
// <boundary_conditions>), each line ending in a newline.
struct ColumnSupports {
  std::string regions, boundaries;
};
ColumnSupports column_supports();

// Points whose whole horizon, and their neighbours' horizons, lie inside the block:
// at least `margin` from every face of [lower, upper].
bool is_interior(const Model& m, Index i, double margin, const Vec3& lower, const Vec3& upper);

}  // namespace periporo::testing
