#include "apps/periporo/progress_line.hpp"

#include <cstdio>

namespace periporo::app {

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
  std::fprintf(stderr, "\r%s%sstep %ld/%ld  t = %.6g s  %.1f steps/s  ETA %.0f s   ", p.stage.c_str(),
               p.stage.empty() ? "" : ": ", p.step, p.total_steps, p.time, rate, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace periporo::app
