// Influence function omega(|xi|): how strongly a bond of reference length r counts.
// Evaluated once at set-up and folded into the bond weight, never in the step.
#pragma once

namespace periporo {

class InfluenceFunction {
 public:
  virtual ~InfluenceFunction() = default;
  // omega(r) for 0 < r <= horizon (and up to horizon + dx/2 with the extended
  // partial-volume rule; implementations clip at zero rather than going negative).
  virtual double value(double r, double horizon) const = 0;
};

}  // namespace periporo
