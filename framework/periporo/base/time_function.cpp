#include "periporo/base/time_function.hpp"

#include <cmath>
#include <numbers>

namespace periporo {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

// Ramps start at t = 0: before it (stages run on negative times) they are 0.
double TimeFunction::value(double t) const {
  const double s = t / ramp_time_;
  if (s < 0 && (kind_ == Kind::ramp || kind_ == Kind::smooth_ramp)) return 0.0;
  switch (kind_) {
    case Kind::constant: return 1.0;
    case Kind::linear: return t;
    case Kind::ramp: return s < 1.0 ? s : 1.0;
    case Kind::smooth_ramp: return s < 1.0 ? s - std::sin(two_pi * s) / two_pi : 1.0;
  }
  return 0.0;
}

double TimeFunction::derivative(double t) const {
  const double s = t / ramp_time_;
  if (s < 0 && (kind_ == Kind::ramp || kind_ == Kind::smooth_ramp)) return 0.0;
  switch (kind_) {
    case Kind::constant: return 0.0;
    case Kind::linear: return 1.0;
    case Kind::ramp: return s < 1.0 ? 1.0 / ramp_time_ : 0.0;
    case Kind::smooth_ramp: return s < 1.0 ? (1.0 - std::cos(two_pi * s)) / ramp_time_ : 0.0;
  }
  return 0.0;
}

double TimeFunction::second_derivative(double t) const {
  const double s = t / ramp_time_;
  if (kind_ == Kind::smooth_ramp && s >= 0.0 && s < 1.0)
    return two_pi * std::sin(two_pi * s) / (ramp_time_ * ramp_time_);
  return 0.0;
}

double TimeFunction::integral(double t) const {
  const double T = ramp_time_;
  const double s = t / T;
  if (s < 0 && (kind_ == Kind::ramp || kind_ == Kind::smooth_ramp)) return 0.0;
  switch (kind_) {
    case Kind::constant: return t;
    case Kind::linear: return 0.5 * t * t;
    case Kind::ramp: return s < 1.0 ? 0.5 * t * s : 0.5 * T + (t - T);
    case Kind::smooth_ramp:
      return s < 1.0 ? T * (0.5 * s * s + (std::cos(two_pi * s) - 1.0) / (two_pi * two_pi))
                     : 0.5 * T + (t - T);
  }
  return 0.0;
}

ParameterSchema TimeFunction::schema() {
  ParameterSchema s;
  s.choice("time_function", {"constant", "linear", "ramp", "smooth_ramp"},
           "Multiplier f(t) of the value: 1; t; min(t/ramp_time, 1); or a ramp with zero "
           "rate at both ends, s - sin(2 pi s)/(2 pi), s = t/ramp_time.")
      .default_value("constant");
  s.real("ramp_time", "s", "Duration of the ramp (ramp and smooth_ramp).")
      .positive()
      .default_value("1");
  return s;
}

TimeFunction TimeFunction::from(const Parameters& p) {
  const std::string& name = p.string("time_function");
  Kind kind = Kind::constant;
  if (name == "linear") kind = Kind::linear;
  if (name == "ramp") kind = Kind::ramp;
  if (name == "smooth_ramp") kind = Kind::smooth_ramp;
  return TimeFunction(kind, p.real("ramp_time"));
}

}  // namespace periporo
