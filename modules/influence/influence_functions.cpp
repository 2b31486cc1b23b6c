// Influence functions omega(r) (docs/theory.md 1.1). Only the shape matters for the plain
// correspondence force; the stabilisation term is linear in omega.
#include <cmath>

#include "periporo/base/registry.hpp"
#include "periporo/interfaces/influence_function.hpp"

namespace periporo {
namespace {

class ConstantInfluence final : public InfluenceFunction {
 public:
  explicit ConstantInfluence(const Parameters&) {}
  static ParameterSchema schema() { return {}; }
  static const char* summary() { return "omega = 1 inside the horizon."; }
  double value(double, double) const override { return 1.0; }
};

class ConicalInfluence final : public InfluenceFunction {
 public:
  explicit ConicalInfluence(const Parameters&) {}
  static ParameterSchema schema() { return {}; }
  static const char* summary() {
    return "omega = 1 - r/delta, clipped at zero (vanishes at the horizon edge).";
  }
  double value(double r, double horizon) const override {
    return std::max(0.0, 1.0 - r / horizon);
  }
};

class GaussianInfluence final : public InfluenceFunction {
 public:
  explicit GaussianInfluence(const Parameters& p) : width_(p.real("width")) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real("width", "", "Decay length as a fraction of delta: omega = exp(-r^2/(width "
                        "delta)^2); 0.4 is Peridigm's choice.")
        .positive()
        .default_value("0.4");
    return s;
  }
  static const char* summary() { return "omega = exp(-r^2 / (width * delta)^2)."; }
  double value(double r, double horizon) const override {
    const double s = r / (width_ * horizon);
    return std::exp(-s * s);
  }

 private:
  double width_;
};

const BuiltinRegistration registration([](Registry& r) {
  r.influence.add<ConstantInfluence>("constant");
  r.influence.add<ConicalInfluence>("conical");
  r.influence.add<GaussianInfluence>("gaussian");
});

}  // namespace
}  // namespace periporo
