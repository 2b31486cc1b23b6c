#include "periporo/base/schedule.hpp"

#include <algorithm>
#include <cmath>

namespace periporo {

Schedule Schedule::from(const Parameters& p) {
  Schedule s;
  if (p.has("every")) s.every_ = p.real("every");
  if (p.has("every_steps")) s.every_steps_ = p.integer("every_steps");
  if (p.has("at")) {
    s.at_ = p.real_list("at");
    std::sort(s.at_.begin(), s.at_.end());
  }
  return s;
}

bool Schedule::due(long step, double t, double dt) {
  const double tolerance = 0.5 * dt;
  bool write = false;
  if (every_ == 0 && every_steps_ == 0 && at_.empty()) return step == 0;
  if (every_steps_ > 0 && step % every_steps_ == 0) write = true;
  if (every_ > 0 && t >= next_time_ - tolerance) {
    write = true;
    // The next multiple of `every` after t: computed, not counted up to (an interval far
    // below t would take forever, or never move next_time_ at all).
    next_time_ = every_ * (std::floor((t + tolerance) / every_) + 1.0);
  }
  while (next_at_ < at_.size() && t >= at_[next_at_] - tolerance) {
    write = true;
    ++next_at_;
  }
  return write;
}

}  // namespace periporo
