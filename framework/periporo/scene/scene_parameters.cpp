#include "periporo/scene/scene_parameters.hpp"

#include <cstdio>

#include "periporo/base/expression.hpp"

namespace periporo {
namespace {

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string expand_value(const std::string& value, const std::map<std::string, double>& names,
                         const SourceLocation& where, const std::string& attribute) {
  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t open = value.find("${", pos);
    if (open == std::string::npos) break;
    const std::size_t close = value.find('}', open);
    if (close == std::string::npos)
      throw InputError(where, "attribute '" + attribute + "': '${' without a closing '}'");
    out += value.substr(pos, open - pos);
    try {
      out += format(evaluate_expression(value.substr(open + 2, close - open - 2), names));
    } catch (const ExpressionError& e) {
      throw InputError(where, "attribute '" + attribute + "': " + e.what());
    }
    pos = close + 1;
  }
  return out + value.substr(pos);
}

void expand_element(XmlDocument& doc, pugi::xml_node node, const std::map<std::string, double>& names) {
  for (pugi::xml_attribute a : node.attributes()) {
    const std::string value = a.value();
    if (value.find("${") != std::string::npos)
      a.set_value(expand_value(value, names, doc.where(node), a.name()).c_str());
  }
  for (pugi::xml_node child : node.children())
    if (child.type() == pugi::node_element && std::string(child.name()) != "parameters")
      expand_element(doc, child, names);
}

}  // namespace

void expand_scene_parameters(XmlDocument& doc) {
  std::map<std::string, double> names;
  const pugi::xml_node section = doc.root().child("parameters");
  if (section) {
    if (section.first_child())
      throw InputError(doc.where(section), "<parameters> takes attributes only (name=\"expression\"), "
                                           "no child elements");
    for (const pugi::xml_attribute a : section.attributes()) {
      const std::string name = a.name();
      if (name == "pi" || name == "deg")
        throw InputError(doc.where(section), "parameter '" + name + "' would hide the built-in constant");
      try {
        names[name] = evaluate_expression(a.value(), names);
      } catch (const ExpressionError& e) {
        throw InputError(doc.where(section), "parameter '" + name + "': " + e.what());
      }
    }
  }
  expand_element(doc, doc.root(), names);
}

}  // namespace periporo
