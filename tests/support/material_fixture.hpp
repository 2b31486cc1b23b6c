// Builds a material through the registry exactly as a scene would (plugin loaded from
// the build tree, attributes validated against its schema).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "periporo/base/registry.hpp"
#include "periporo/interfaces/constitutive_model.hpp"
#include "periporo/plugin/plugin_loader.hpp"

namespace periporo::testing {

inline std::unique_ptr<ConstitutiveModel> make_material(const std::string& plugin, const std::string& type,
                                                        std::map<std::string, std::string> attributes) {
  static Registry registry = Registry::with_builtins();
  static PluginLoader loader({PERIPORO_TEST_PLUGIN_DIR});
  loader.load(plugin, registry, {"test", 0, "plugin"});
  attributes.emplace("name", "m");
  attributes.emplace("density", "2000");
  const SourceLocation where{"test.xml", 1, "material"};
  const auto& entry = registry.material.find(type, where);
  return entry.create(validate_parameters(entry.schema, attributes, where, 3));
}

}  // namespace periporo::testing
