// When an output writes: every so much simulated time, every so many steps, and/or at
// listed times. With none of these, an output writes at the start and at the end.
// Every output also writes the final state, once.
#pragma once

#include <vector>

#include "periporo/base/parameters.hpp"

namespace periporo {

class Schedule {
 public:
  Schedule() = default;
  static Schedule from(const Parameters& output_parameters);

  // Whether a write is due at (step, t), given the step size dt. Call once per step.
  bool due(long step, double t, double dt);
  // The `every` interval (s), 0 if none.
  double interval() const { return every_; }

 private:
  double every_ = 0;
  long every_steps_ = 0;
  std::vector<double> at_;
  std::size_t next_at_ = 0;
  double next_time_ = 0;
};

}  // namespace periporo
