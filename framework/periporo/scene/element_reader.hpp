// Validating access to the elements of an XML document (scene or material-point file):
// attributes against schemas, allowed children, components through a factory, plugin
// sections. Internal to scene/*.cpp (it brings in pugixml).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "periporo/base/registry.hpp"
#include "periporo/scene/xml_document.hpp"

namespace periporo {

class PluginLoader;

std::string join_names(const std::vector<std::string>& names);

class ElementReader {
 public:
  explicit ElementReader(XmlDocument& doc) : doc_(doc) {}

 protected:
  void set_dimension(int dimension) { dimension_ = dimension; }
  SourceLocation where(const pugi::xml_node& n) const { return doc_.where(n); }

  Parameters params(const pugi::xml_node& n, const ParameterSchema& schema,
                    const std::vector<std::string>& ignored = {}) const {
    return validate_parameters(schema, XmlDocument::attributes(n), where(n), dimension_, ignored);
  }

  // Checks that the element children of `parent` are among `allowed`.
  void expect_children(const pugi::xml_node& parent, const std::vector<std::string>& allowed) const;
  // Each of `names` may appear once among the children of parent (the first would win).
  void expect_at_most_one(const pugi::xml_node& parent, const std::vector<std::string>& names) const;

  pugi::xml_node required_child(const char* name) const;

  // A component from the element's `type` attribute; its other attributes are validated
  // against the component's schema (returned in *out if asked).
  // `common` names attributes that the caller reads itself (besides `type`).
  template <class Base>
  std::unique_ptr<Base> create(const Factory<Base>& factory, const pugi::xml_node& n,
                               Parameters* out = nullptr, const std::vector<std::string>& common = {}) const {
    const std::string type = n.attribute("type").value();
    if (type.empty())
      throw InputError(where(n), "missing attribute 'type'; known " + factory.kind() +
                                     " types: " + join_names(factory.names()));
    const auto& entry = factory.find(type, where(n));
    std::vector<std::string> ignored = common;
    ignored.push_back("type");
    Parameters p = params(n, entry.schema, ignored);
    auto object = entry.create(p);
    if (out) *out = std::move(p);
    return object;
  }

  // The component used when the scene omits its element, with its schema's defaults.
  template <class Base>
  std::unique_ptr<Base> create_default(const Factory<Base>& factory, const std::string& type) const {
    const auto& entry = factory.find(type, where(doc_.root()));
    return entry.create(validate_parameters(entry.schema, {}, where(doc_.root()), dimension_));
  }

  // Loads the plugins of a <plugins> section (if present); `base` resolves relative paths.
  void load_plugins(const pugi::xml_node& section, PluginLoader& loader, Registry& registry,
                    const std::filesystem::path& base) const;

  XmlDocument& doc_;
  int dimension_ = 3;
};

}  // namespace periporo
