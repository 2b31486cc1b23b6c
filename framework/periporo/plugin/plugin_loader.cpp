#include "periporo/plugin/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "periporo/plugin/plugin_api.hpp"

#ifndef PERIPORO_BUILD_PLUGIN_DIR
#define PERIPORO_BUILD_PLUGIN_DIR ""
#endif
#ifndef PERIPORO_INSTALL_PLUGIN_DIR
#define PERIPORO_INSTALL_PLUGIN_DIR "lib/periporo"
#endif

namespace periporo {

namespace fs = std::filesystem;

namespace {
const std::string kPrefix = "libperiporo_";
const std::string kSuffix = ".so";

fs::path executable_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::string join(const std::vector<fs::path>& dirs) {
  std::string s;
  for (const auto& d : dirs) s += (s.empty() ? "" : ", ") + d.string();
  return s.empty() ? "(empty)" : s;
}
}  // namespace

PluginLoader::PluginLoader(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {}

std::vector<fs::path> PluginLoader::default_search_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("PERIPORO_PLUGIN_PATH")) {
    std::string list = env, item;
    for (std::size_t start = 0; start <= list.size();) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      item = list.substr(start, end - start);
      if (!item.empty()) dirs.emplace_back(item);
      start = end + 1;
    }
  }
  const fs::path exe_dir = executable_directory();
  if (!exe_dir.empty()) dirs.push_back(exe_dir.parent_path() / PERIPORO_INSTALL_PLUGIN_DIR);
  if (std::string(PERIPORO_BUILD_PLUGIN_DIR).size() > 0) dirs.emplace_back(PERIPORO_BUILD_PLUGIN_DIR);
  // Once each (run from the build tree, the installation folder is the build folder).
  std::vector<fs::path> unique;
  for (const auto& d : dirs)
    if (std::find(unique.begin(), unique.end(), d.lexically_normal()) == unique.end()) unique.push_back(d.lexically_normal());
  return unique;
}

std::string PluginLoader::file_name(const std::string& plugin_name) {
  return kPrefix + plugin_name + kSuffix;
}

void PluginLoader::prepend_directory(const fs::path& directory) {
  search_path_.insert(search_path_.begin(), directory);
}

void PluginLoader::load(const std::string& name, Registry& registry, const SourceLocation& where) {
  if (std::find(loaded_.begin(), loaded_.end(), name) != loaded_.end()) return;
  if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
    throw InputError(where, "plugin name '" + name + "' must be a plain name such as 'elastic'");
  fs::path found;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (fs::is_regular_file(dir / file_name(name), ec)) {
      found = dir / file_name(name);
      break;
    }
  }
  if (found.empty())
    throw InputError(where, "plugin '" + name + "' not found: no " + file_name(name) +
                                " in the plugin search path: " + join(search_path_) +
                                " (set PERIPORO_PLUGIN_PATH or <plugins path=...>)");
  void* handle = dlopen(found.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw InputError(where, "cannot load plugin " + found.string() + ": " + dlerror());
  // Handles stay open for the life of the process: components' code lives there.
  using AbiFunction = int (*)();
  using RegisterFunction = void (*)(Registry&);
  auto abi = reinterpret_cast<AbiFunction>(dlsym(handle, "periporo_plugin_abi_version"));
  auto reg = reinterpret_cast<RegisterFunction>(dlsym(handle, "periporo_plugin_register"));
  if (abi == nullptr || reg == nullptr)
    throw InputError(where, found.string() +
                                " is not a periporo plugin (it lacks the PERIPORO_PLUGIN entry points)");
  if (abi() != PERIPORO_PLUGIN_ABI_VERSION)
    throw InputError(where, found.string() + " was built for plugin ABI version " +
                                std::to_string(abi()) + ", this program uses version " +
                                std::to_string(PERIPORO_PLUGIN_ABI_VERSION) + ": rebuild the plugin");
  registry.set_origin("plugin " + name);
  reg(registry);
  registry.set_origin("built-in");
  loaded_.push_back(name);
}

std::vector<std::string> PluginLoader::available() const {
  std::set<std::string> names;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string f = entry.path().filename().string();
      if (f.size() > kPrefix.size() + kSuffix.size() && f.rfind(kPrefix, 0) == 0 &&
          f.compare(f.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
        names.insert(f.substr(kPrefix.size(), f.size() - kPrefix.size() - kSuffix.size()));
    }
  }
  return {names.begin(), names.end()};
}

std::vector<std::string> PluginLoader::load_all(Registry& registry) {
  const auto names = available();
  for (const auto& n : names) load(n, registry, {"<plugin search path>", 0, ""});
  return names;
}

}  // namespace periporo
