#include "periporo/scene/element_reader.hpp"

#include <algorithm>
#include <sstream>

#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_schema.hpp"

namespace periporo {

namespace fs = std::filesystem;

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void ElementReader::expect_children(const pugi::xml_node& parent,
                                    const std::vector<std::string>& allowed) const {
  for (const auto& child : parent.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string name = child.name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    const std::string hint = closest_name(name, allowed);
    throw InputError(where(child), "unknown element <" + name + "> inside <" + parent.name() + ">" +
                                       (hint.empty() ? "" : " (did you mean <" + hint + ">?)") +
                                       "; expected: " + (allowed.empty() ? "(none)" : join_names(allowed)));
  }
}

void ElementReader::expect_at_most_one(const pugi::xml_node& parent, const std::vector<std::string>& names) const {
  for (const auto& name : names) {
    const pugi::xml_node first = parent.child(name.c_str());
    if (!first) continue;
    if (const pugi::xml_node second = first.next_sibling(name.c_str()))
      throw InputError(where(second), "a second <" + name + "> inside <" + parent.name() + "> (the first is at line " +
                                          std::to_string(where(first).line) + "); give one, or merge them");
  }
}

pugi::xml_node ElementReader::required_child(const char* name) const {
  pugi::xml_node n = doc_.root().child(name);
  if (!n) throw InputError(where(doc_.root()), std::string("missing required element <") + name + ">");
  return n;
}

void ElementReader::load_plugins(const pugi::xml_node& section, PluginLoader& loader, Registry& registry,
                                 const fs::path& base) const {
  if (!section) return;
  expect_children(section, {"plugin"});
  const Parameters sp = params(section, scene_schema::plugins());
  if (sp.has("path")) {
    std::stringstream dirs(sp.string("path"));
    std::vector<fs::path> list;
    for (std::string d; std::getline(dirs, d, ':');)
      if (!d.empty()) list.push_back(fs::path(d).is_absolute() ? fs::path(d) : base / d);
    for (auto it = list.rbegin(); it != list.rend(); ++it) loader.prepend_directory(*it);
  }
  for (const auto& n : section.children("plugin"))
    loader.load(params(n, scene_schema::plugin()).string("name"), registry, where(n));
}

}  // namespace periporo
