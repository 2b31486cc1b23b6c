// Shared part of the outputs that write a list of point fields (vtk, point_table): the
// `name` and `fields` attributes, the fields asked for (which may create diagnostics),
// and their resolution at bind time.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "modules/output/point_fields.hpp"
#include "periporo/interfaces/output.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {

class FieldListOutput : public Output {
 public:
  explicit FieldListOutput(const Parameters& p) : parameters_(p), name_(p.string("name")) {
    std::stringstream words(p.string("fields"));
    for (std::string w; words >> w;) requested_.push_back(w);
  }

  std::vector<std::string> requested_fields() const override { return requested_; }

  void bind(const SetupContext& context) override {
    requested_ = resolve_field_names(context.model(), requested_, parameters_);
  }

 protected:
  Parameters parameters_;
  std::string name_;
  std::vector<std::string> requested_;
};

}  // namespace periporo
