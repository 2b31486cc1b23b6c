#include "periporo/scene/xml_document.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "periporo/base/parameters.hpp"

namespace periporo {

namespace {
std::vector<std::size_t> find_line_starts(const std::string& text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t k = 0; k < text.size(); ++k)
    if (text[k] == '\n') starts.push_back(k + 1);
  return starts;
}

int line_of(const std::vector<std::size_t>& starts, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  auto it = std::upper_bound(starts.begin(), starts.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - starts.begin());
}
}  // namespace

XmlDocument::XmlDocument(const std::string& text, std::string name)
    : text_(text), name_(std::move(name)), line_starts_(find_line_starts(text_)) {
  for (const char* forbidden : {"<!DOCTYPE", "<!ENTITY"}) {
    const auto at = text_.find(forbidden);
    if (at != std::string::npos)
      throw InputError({name_, line_of(line_starts_, static_cast<std::ptrdiff_t>(at)), ""},
                       std::string("scene files may not contain ") + forbidden +
                           " declarations (entity expansion is refused)");
  }
  const pugi::xml_parse_result result =
      document_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw InputError({name_, line_of(line_starts_, result.offset), ""},
                     std::string("XML syntax error: ") + result.description());
  }
  if (!document_.document_element())
    throw InputError({name_, 1, ""}, "the file holds no XML element");
  refuse_bad_structure(document_.document_element());
}

// XML forbids an attribute twice on one element, but pugixml keeps both (the first would
// win, silently, and the saved scene.xml would not be valid XML). The readers of shapes
// recurse, so the nesting depth is bounded here, far above what a scene needs.
void XmlDocument::refuse_bad_structure(const pugi::xml_node& node) const {
  constexpr int max_depth = 64;
  std::vector<std::pair<pugi::xml_node, int>> pending{{node, 1}};
  while (!pending.empty()) {  // iterative: a deeply nested file must not exhaust the stack
    const auto [n, depth] = pending.back();
    pending.pop_back();
    if (depth > max_depth)
      throw InputError(where(n), "elements nested deeper than " + std::to_string(max_depth) + " levels");
    for (auto a = n.first_attribute(); a; a = a.next_attribute())
      for (auto b = a.next_attribute(); b; b = b.next_attribute())
        if (std::string(a.name()) == b.name())
          throw InputError(where(n), std::string("attribute '") + a.name() + "' is given twice");
    for (const auto& child : n.children())
      if (child.type() == pugi::node_element) pending.emplace_back(child, depth + 1);
  }
}

XmlDocument XmlDocument::from_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string(), 0, ""}, "cannot open the scene file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return XmlDocument(buffer.str(), path.string());
}

SourceLocation XmlDocument::where(const pugi::xml_node& node) const {
  return {name_, line_of(line_starts_, node.offset_debug()), node.name()};
}

std::map<std::string, std::string> XmlDocument::attributes(const pugi::xml_node& node) {
  std::map<std::string, std::string> out;
  for (const auto& a : node.attributes()) out[a.name()] = a.value();
  return out;
}

namespace {
bool matches_key(const pugi::xml_node& node, const std::string& key) {
  for (const char* attribute : {"name", "type", "region"})
    if (key == node.attribute(attribute).value()) return true;
  return false;
}
}  // namespace

void XmlDocument::apply_override(const std::string& assignment) {
  const SourceLocation cli{"<command line>", 0, "--set " + assignment};
  const auto eq = assignment.find('=');
  const auto dot = assignment.rfind('.', eq);
  if (eq == std::string::npos || dot == std::string::npos || dot == 0)
    throw InputError(cli, "expected PATH.ATTRIBUTE=VALUE, e.g. integrator.end_time=0.5 or "
                          "materials/material[soil].density=1800");
  const std::string path = assignment.substr(0, dot);
  const std::string attribute = assignment.substr(dot + 1, eq - dot - 1);
  const std::string value = assignment.substr(eq + 1);

  std::vector<pugi::xml_node> current{root()};
  std::stringstream segments(path);
  std::string segment;
  while (std::getline(segments, segment, '/')) {
    std::string element = segment, key;
    if (const auto open = segment.find('['); open != std::string::npos && segment.back() == ']') {
      element = segment.substr(0, open);
      key = segment.substr(open + 1, segment.size() - open - 2);
    }
    std::vector<pugi::xml_node> next;
    for (const auto& parent : current)
      for (const auto& child : parent.children(element.c_str()))
        if (key.empty() || matches_key(child, key)) next.push_back(child);
    if (next.empty()) throw InputError(cli, "no element matches '" + segment + "' in '" + path + "'");
    current = next;
  }
  if (current.size() > 1)
    throw InputError(cli, "'" + path + "' matches " + std::to_string(current.size()) +
                              " elements; select one with [name]");
  pugi::xml_node target = current.front();
  pugi::xml_attribute a = target.attribute(attribute.c_str());
  // Every attribute of <parameters> is a definition, so no schema would catch a misspelt
  // name there: an override may only change a parameter the scene defines.
  if (!a && target.parent() == root() && std::string(target.name()) == "parameters") {
    std::vector<std::string> defined;
    for (const auto& d : target.attributes()) defined.emplace_back(d.name());
    const std::string hint = closest_name(attribute, defined);
    std::string known;
    for (const auto& d : defined) known += (known.empty() ? "" : ", ") + d;
    throw InputError(cli, "the scene defines no parameter '" + attribute + "'" +
                              (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; defined: " +
                              (known.empty() ? "none" : known));
  }
  if (!a) a = target.append_attribute(attribute.c_str());
  a.set_value(value.c_str());
}

}  // namespace periporo
