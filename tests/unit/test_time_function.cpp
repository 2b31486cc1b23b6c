// Time functions: derivative and integral agree with the value (central differences and
// trapezoidal quadrature, tolerances set by the step h).
#include <catch2/catch.hpp>

#include "periporo/base/time_function.hpp"

using periporo::TimeFunction;

TEST_CASE("time functions are consistent with their derivatives and integrals") {
  for (auto kind : {TimeFunction::Kind::constant, TimeFunction::Kind::linear,
                    TimeFunction::Kind::ramp, TimeFunction::Kind::smooth_ramp}) {
    const TimeFunction f(kind, 0.3);
    const double h = 1e-5;
    double integral = 0;
    for (double t = 0; t < 0.6 - 1e-12; t += h) {
      integral += 0.5 * h * (f.value(t) + f.value(t + h));
      const double tm = t + 0.5 * h;
      if (std::abs(tm - 0.3) > 2 * h && tm > 2 * h) {  // away from the kinks at 0 and at the ramp time
        CHECK(f.derivative(tm) == Approx((f.value(tm + h) - f.value(tm - h)) / (2 * h)).margin(1e-6));
        CHECK(f.second_derivative(tm) ==
              Approx((f.derivative(tm + h) - f.derivative(tm - h)) / (2 * h)).margin(1e-4));
      }
    }
    CHECK(f.integral(0.6) == Approx(integral).epsilon(1e-8));
  }
}

TEST_CASE("ramps are zero before t = 0 (stages run on negative times)") {
  for (auto kind : {TimeFunction::Kind::ramp, TimeFunction::Kind::smooth_ramp}) {
    const TimeFunction f(kind, 0.5);
    for (double t : {-10.0, -0.3, -1e-9}) {
      CHECK(f.value(t) == 0.0);
      CHECK(f.derivative(t) == 0.0);
      CHECK(f.second_derivative(t) == 0.0);
    }
  }
  CHECK(TimeFunction(TimeFunction::Kind::constant, 0.5).value(-3) == 1.0);
}

TEST_CASE("ramps start at zero and end at one") {
  for (auto kind : {TimeFunction::Kind::ramp, TimeFunction::Kind::smooth_ramp}) {
    const TimeFunction f(kind, 0.5);
    CHECK(f.value(0) == 0);
    CHECK(f.value(0.5) == Approx(1));
    CHECK(f.value(2) == 1);
  }
  CHECK(TimeFunction(TimeFunction::Kind::smooth_ramp, 0.5).derivative(0) == 0);
}
