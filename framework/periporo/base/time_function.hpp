// Scalar time functions that scale boundary values: value(t) = amplitude * f(t).
// Each knows its derivative and integral in closed form, so a prescribed velocity and
// the displacement it implies always agree exactly.
#pragma once

#include <string>

#include "periporo/base/parameters.hpp"

namespace periporo {

class TimeFunction {
 public:
  enum class Kind { constant, linear, ramp, smooth_ramp };

  TimeFunction() = default;
  TimeFunction(Kind kind, double ramp_time) : kind_(kind), ramp_time_(ramp_time) {}

  double value(double t) const;
  double derivative(double t) const;
  double second_derivative(double t) const;  // zero at the kinks of the linear ramp
  double integral(double t) const;  // from 0 to t

  // Parameters "time_function" and "ramp_time", merged into schemas that use them.
  static ParameterSchema schema();
  static TimeFunction from(const Parameters& parameters);

 private:
  Kind kind_ = Kind::constant;
  double ramp_time_ = 1.0;
};

}  // namespace periporo
