// A progress line on a terminal: step, simulated time, steps per second and ETA,
// redrawn at most a few times a second. Silent when disabled.
#pragma once

#include <chrono>
#include <string>

#include "periporo/simulation/simulation.hpp"

namespace periporo::app {

// A duration in the unit that reads best (s, min, h, days).
std::string readable_duration(double seconds);

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void update(const Progress& p);
  void finish();  // ends the line (if anything was drawn)

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::string stage_;
};

}  // namespace periporo::app
