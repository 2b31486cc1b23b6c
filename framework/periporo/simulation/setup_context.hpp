// What a component may look at while it binds to the assembled model: the model and the
// named regions of the scene.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "periporo/base/parameters.hpp"
#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// A named set of points, selected in the reference configuration.
struct Region {
  std::string name;
  std::vector<Index> points;  // increasing
  SourceLocation where;
};

class SetupContext {
 public:
  SetupContext(const Model& model, const std::map<std::string, Region>& regions)
      : model_(model), regions_(regions) {}

  const Model& model() const { return model_; }
  // The region named by the string parameter `attribute` of p; an unknown name is an
  // input error at p's element, listing the known regions.
  const Region& region(const Parameters& p, const std::string& attribute = "region") const;

 private:
  const Model& model_;
  const std::map<std::string, Region>& regions_;
};

}  // namespace periporo
