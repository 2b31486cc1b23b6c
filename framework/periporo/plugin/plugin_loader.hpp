// Finds and loads plugin libraries with dlopen. Plugins are looked up by name, only in
// the directories of the search path, in order: directories named by the scene, then
// PERIPORO_PLUGIN_PATH (':'-separated), then the install location next to the program
// and the build tree's plugin folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "periporo/base/error.hpp"

namespace periporo {

struct Registry;

class PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::filesystem::path> search_path = default_search_path());

  static std::vector<std::filesystem::path> default_search_path();
  static std::string file_name(const std::string& plugin_name);  // libperiporo_<name>.so

  void prepend_directory(const std::filesystem::path& directory);
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  // Loads plugin `name` once and registers its components. Errors name `where`.
  void load(const std::string& name, Registry& registry, const SourceLocation& where);
  // Loads every plugin found on the search path (for `periporo list`).
  std::vector<std::string> load_all(Registry& registry);
  // Names of the plugins found on the search path.
  std::vector<std::string> available() const;

 private:
  std::vector<std::filesystem::path> search_path_;
  std::vector<std::string> loaded_;
};

}  // namespace periporo
