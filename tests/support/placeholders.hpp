// Scene templates for tests and benchmarks: each {key} of a text replaced by its value.
// (Scenes themselves can use <parameters> and ${...}; these templates also vary whole
// elements and attribute names.)
#pragma once

#include <map>
#include <string>

namespace periporo::testing {

inline std::string substitute(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string token = "{" + key + "}";
    for (auto at = text.find(token); at != std::string::npos; at = text.find(token))
      text.replace(at, token.size(), value);
  }
  return text;
}

}  // namespace periporo::testing
