// libFuzzer target over scene parsing and checking: any byte string is read as a scene
// and fully assembled (plugins, lattice, bonds, regions, boundary conditions, outputs),
// exactly as `periporo check` does. An InputError is the expected answer to bad input;
// a crash, a sanitizer report, a hang or unbounded memory is a bug. The size limits keep
// each input's model small.
#include <cstddef>
#include <cstdint>
#include <string>

#include "periporo/base/registry.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_builder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static periporo::Registry registry = periporo::Registry::with_builtins();
  periporo::PluginLoader plugins({PERIPORO_FUZZ_PLUGIN_DIR});
  periporo::SceneOptions options;
  options.max_points = 2e4;
  options.max_bonds = 2e6;
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    periporo::build_scene_from_text(text, "fuzz.xml", registry, plugins, options);
  } catch (const periporo::InputError&) {
  }
  return 0;
}
