#include "periporo/simulation/setup_context.hpp"

namespace periporo {

const Region& SetupContext::region(const Parameters& p, const std::string& attribute) const {
  const std::string& name = p.string(attribute);
  auto it = regions_.find(name);
  if (it != regions_.end()) return it->second;
  std::vector<std::string> known;
  std::string list;
  for (const auto& [n, r] : regions_) {
    known.push_back(n);
    list += (list.empty() ? "" : ", ") + n;
  }
  const std::string hint = closest_name(name, known);
  p.fail(attribute, "unknown region '" + name + "'" +
                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                        "; defined regions: " + list);
}

}  // namespace periporo
