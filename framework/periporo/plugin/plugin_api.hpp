// What a plugin library (a material, or any other component) exports. A plugin is a
// shared library named libperiporo_<name>.so that defines its entry points with
// PERIPORO_PLUGIN(function), where function(Registry&) registers its components.
#pragma once

#include "periporo/base/registry.hpp"

// Bumped whenever an interface a plugin implements changes layout or meaning.
#define PERIPORO_PLUGIN_ABI_VERSION 5  // 2: coupled fields (Registry::field, field hooks on BoundaryCondition); 3: Model::bond_weight_rule; 4: Factory::Entry::ranks, BoundaryCondition::support_force(model); 5: ConstitutiveModel::set_strength_factor

#define PERIPORO_PLUGIN(register_function)                                          \
  extern "C" __attribute__((visibility("default"))) int periporo_plugin_abi_version() { \
    return PERIPORO_PLUGIN_ABI_VERSION;                                              \
  }                                                                                  \
  extern "C" __attribute__((visibility("default"))) void periporo_plugin_register(   \
      periporo::Registry& registry) {                                                \
    register_function(registry);                                                     \
  }
