// Assembles a Simulation from an XML scene: validates every element against its schema,
// loads the plugins it names, generates the lattice, builds bonds and binds boundary
// conditions and outputs. Nothing is written anywhere; a bad scene throws InputError.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "periporo/base/parameters.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo {

struct Registry;
class PluginLoader;

struct SceneOptions {
  std::vector<std::string> overrides;  // "--set PATH.ATTRIBUTE=VALUE" assignments
  // Size limits, checked before anything large is allocated: a scene beyond them is an
  // input error (a typo in the spacing should not exhaust the machine's memory).
  double max_points = 5e7;
  double max_bonds = 5e9;
  // An untrusted scene: <plugins path=...> (which loads code from folders the scene names)
  // is refused; plugins come only from PERIPORO_PLUGIN_PATH and the installation.
  bool no_plugin_path = false;
};

struct Scene {
  std::string title;
  std::string source;  // file name or label
  std::string text;    // the scene after overrides, as XML
  std::unique_ptr<Simulation> simulation;
  // What `check` and `run` print before running: accepted, but probably not meant.
  std::vector<std::string> warnings;
};

Scene build_scene_from_file(const std::filesystem::path& file, Registry& registry,
                            PluginLoader& plugins, const SceneOptions& options = {});
Scene build_scene_from_text(const std::string& text, const std::string& name, Registry& registry,
                            PluginLoader& plugins, const SceneOptions& options = {});

// Documentation of the scene's own (non-component) elements, for `periporo list`.
struct SceneElementDoc {
  std::string path;     // e.g. "periporo/discretization"
  std::string summary;
  ParameterSchema schema;
};
std::vector<SceneElementDoc> scene_element_docs();

}  // namespace periporo
