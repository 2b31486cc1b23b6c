// An XML scene held in memory with the means to say where each element came from.
// Only scene/*.cpp include this header (it brings in pugixml).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "periporo/base/error.hpp"

namespace periporo {

class XmlDocument {
 public:
  // Parses text; `name` is the file name used in messages. Refuses DOCTYPE and entity
  // declarations outright (no entity expansion, no external entities).
  XmlDocument(const std::string& text, std::string name);
  static XmlDocument from_file(const std::filesystem::path& path);

  pugi::xml_node root() const { return document_.document_element(); }
  SourceLocation where(const pugi::xml_node& node) const;
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  // Applies one "--set PATH.ATTRIBUTE=VALUE" override; PATH is a '/'-separated list of
  // element names below the root, each optionally with [key] that matches an element
  // whose name, type or region attribute equals key.
  void apply_override(const std::string& assignment);

  // Attributes of an element as name -> text.
  static std::map<std::string, std::string> attributes(const pugi::xml_node& node);

 private:
  // Refuses an attribute given twice on one element, and nesting deeper than max_depth.
  void refuse_bad_structure(const pugi::xml_node& node) const;
  std::string text_;
  std::string name_;
  pugi::xml_document document_;
  std::vector<std::size_t> line_starts_;
};

}  // namespace periporo
