#include "apps/periporo/progress_line.hpp"

#include <cstdio>
#include <string>

namespace periporo::app {

// "42 s", "17 min", "3.2 h", "12 days": a remaining time a person reads at a glance.
std::string readable_duration(double seconds) {
  char text[32];
  if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  else if (seconds < 172800) std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  else std::snprintf(text, sizeof text, "%.0f days", seconds / 86400);
  return text;
}

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressLine::update(const Progress& p) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (p.stage != stage_) {  // each stage and the main run count their own steps
    stage_ = p.stage;
    start_ = now;
  }
  if (now - last_ < std::chrono::milliseconds(250) && p.step != p.total_steps) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? double(p.step) / elapsed : 0.0;
  const double eta = rate > 0 ? double(p.total_steps - p.step) / rate : 0.0;
  std::fprintf(stderr, "\r%s%sstep %ld/%ld  t = %.6g s  %.1f steps/s  ETA %s   ", p.stage.c_str(),
               p.stage.empty() ? "" : ": ", p.step, p.total_steps, p.time, rate, readable_duration(eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace periporo::app
