#include "modules/landslide/landslide_measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Point i's horizontal coordinate along the slope (x) and its height (y in 2D, z in 3D)
// in a per-point array of D components. In 3D the measures see the slope from the side:
// every y lies on the same x-height section, so a profile is the envelope over the width.
double along(const Model& m, const std::vector<double>& v, Size i) {
  return v[static_cast<Size>(m.dimension) * i];
}
double height(const Model& m, const std::vector<double>& v, Size i) {
  const Size D = static_cast<Size>(m.dimension);
  return v[D * i + D - 1];
}
}  // namespace

double displacement_since(const Model& m, const std::vector<double>& start, Size i) {
  const Size D = static_cast<Size>(m.dimension);
  double u2 = 0;
  for (Size d = 0; d < D; ++d) {
    const double u = m.displacement[D * i + d] - (start.empty() ? 0.0 : start[D * i + d]);
    u2 += u * u;
  }
  return std::sqrt(u2);
}

// Half the horizontal extent of point i's deformed cell, F applied to the cell of side dx:
// dx/2 (|F_xx| + |F_xh|), with h the height axis (in 3D the cell's y extent is across the
// section and is left out).
double cell_half_width(const Model& m, Size i) {
  const Mat3& F = m.deformation_gradient[i];
  const int up = m.dimension - 1;
  return 0.5 * m.spacing * (std::abs(F(0, 0)) + std::abs(F(0, up)));
}

SurfaceProfile surface_profile(const Model& m, double x0, double x1, double bin) {
  SurfaceProfile p;
  p.x0 = x0;
  p.bin = bin;
  const Size bins = static_cast<Size>(std::max(1.0, std::ceil((x1 - x0) / bin)));
  p.height.assign(bins, nan);
  const auto raise = [&](double k, double top) {
    if (k < 0 || k >= static_cast<double>(bins)) return;
    double& h = p.height[static_cast<Size>(k)];
    if (std::isnan(h) || top > h) h = top;
  };
  for (Size i = 0; i < m.point_count(); ++i) {
    if (m.is_removed(i)) continue;  // taken out of the body by an event: no longer ground
    const double x = along(m, m.position, i), top = height(m, m.position, i) + 0.5 * m.spacing;
    const double own = std::floor((x - x0) / bin);
    raise(own, top);
    // A stretched layer's columns stand farther apart than a bin: each point also covers
    // the bins whose centre its deformed cell spans, so that a bin between two columns
    // reads their tops and not a lower point (a notch of the binning, not of the ground).
    const double a = cell_half_width(m, i);
    for (double k = std::ceil((x - a - x0) / bin - 0.5); k + 0.5 < (x + a - x0) / bin; ++k)
      if (k != own && std::abs(x0 + (k + 0.5) * bin - x) < a) raise(k, top);
  }
  return p;
}

SlopeReference slope_reference(const Model& m, double toe) {
  SlopeReference r;
  r.spacing = m.spacing;
  r.toe = toe;
  double x_min = 1e300, x_max = -1e300;
  r.front_x = -1e300;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double X = along(m, m.reference_position, i);
    r.plateau_height = std::max(r.plateau_height, height(m, m.reference_position, i) + 0.5 * m.spacing);
    x_min = std::min(x_min, X);
    x_max = std::max(x_max, X);
    if (X <= toe) r.front_x = std::max(r.front_x, X + 0.5 * m.spacing);
  }
  // Columns of points: the crest is the right edge of the last full-height column.
  r.crest_x = x_min;
  std::vector<double> top;
  const Size columns = static_cast<Size>(std::ceil((x_max - x_min) / m.spacing)) + 2;
  top.assign(columns, -1e300);
  for (Size i = 0; i < m.point_count(); ++i) {
    const Size k = static_cast<Size>(std::floor((along(m, m.reference_position, i) - x_min) / m.spacing + 0.5));
    top[k] = std::max(top[k], height(m, m.reference_position, i) + 0.5 * m.spacing);
  }
  for (Size k = 0; k < columns && top[k] > r.plateau_height - 0.5 * m.spacing; ++k)
    r.crest_x = x_min + (static_cast<double>(k) + 0.5) * m.spacing;
  return r;
}

double retrogression(const Model& m, const SlopeReference& ref, double threshold, const std::vector<double>& start) {
  double x = nan;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double X = along(m, m.reference_position, i);
    if (displacement_since(m, start, i) > threshold && (std::isnan(x) || X < x)) x = X;
  }
  return ref.crest_x - x;
}

double run_out(const Model& m, const SlopeReference& ref) {
  double front = -1e300;
  for (Size i = 0; i < m.point_count(); ++i)
    if (along(m, m.reference_position, i) <= ref.toe && !m.is_removed(i))
      front = std::max(front, along(m, m.position, i) + 0.5 * m.spacing);
  return front - ref.front_x;
}

namespace {
// Inclination (deg) of the least-squares line through the bins next to `apex`, stepping
// by `step` while the profile stays above floor. The apex bin itself is left out: the
// true apex lies anywhere within it, so it may belong to the other flank.
double flank_inclination(const SurfaceProfile& p, Size apex, int step, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (long k = static_cast<long>(apex) + step; k >= 0 && k < static_cast<long>(p.height.size()); k += step) {
    const double h = p.height[static_cast<Size>(k)];
    if (std::isnan(h) || (h < floor && n >= 2)) break;
    const double x = p.x(static_cast<Size>(k));
    sx += x, sy += h, sxx += x * x, sxy += x * h;
    ++n;
    if (h < floor) break;
  }
  if (n < 2) return 90.0;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(std::abs(slope)) * 180.0 / M_PI;
}
}  // namespace

SurfaceProfile close_narrow_gaps(const SurfaceProfile& p, double width) {
  const long n = static_cast<long>(p.height.size());
  const long half = static_cast<long>(std::floor(0.5 * width / p.bin));
  if (half <= 0) return p;
  // Running max (min) over [k - half, k + half], empty bins left out.
  const auto sweep = [&](const std::vector<double>& in, bool take_max) {
    std::vector<double> out(in.size(), std::nan(""));
    for (long k = 0; k < n; ++k) {
      if (std::isnan(in[static_cast<Size>(k)])) continue;
      double v = in[static_cast<Size>(k)];
      for (long j = std::max(0L, k - half); j <= std::min(n - 1, k + half); ++j) {
        const double h = in[static_cast<Size>(j)];
        if (!std::isnan(h)) v = take_max ? std::max(v, h) : std::min(v, h);
      }
      out[static_cast<Size>(k)] = v;
    }
    return out;
  };
  SurfaceProfile closed = p;
  closed.height = sweep(sweep(p.height, true), false);
  return closed;
}

std::vector<Horst> find_horsts(const SurfaceProfile& p, double x_from, double x_to, double prominence) {
  std::vector<Horst> horsts;
  const long n = static_cast<long>(p.height.size());
  const auto h = [&](long k) { return p.height[static_cast<Size>(k)]; };
  for (long k = 1; k + 1 < n; ++k) {
    const double x = p.x(static_cast<Size>(k));
    if (x < x_from || x > x_to || std::isnan(h(k))) continue;
    if (!(h(k) >= h(k - 1) && h(k) > h(k + 1))) continue;  // a peak (plateaus: rightmost bin)
    // Lowest point on each side before a higher one (or a gap, or the end).
    double low_left = h(k), low_right = h(k);
    for (long j = k - 1; j >= 0 && !std::isnan(h(j)) && h(j) <= h(k); --j) low_left = std::min(low_left, h(j));
    for (long j = k + 1; j < n && !std::isnan(h(j)) && h(j) <= h(k); ++j) low_right = std::min(low_right, h(j));
    if (h(k) - low_left < prominence || h(k) - low_right < prominence) continue;
    Horst s;
    s.x = x;
    s.height = h(k);
    s.left_flank_deg = flank_inclination(p, static_cast<Size>(k), -1, h(k) - prominence);
    s.right_flank_deg = flank_inclination(p, static_cast<Size>(k), +1, h(k) - prominence);
    s.apex_deg = 180.0 - s.left_flank_deg - s.right_flank_deg;
    horsts.push_back(s);
  }
  return horsts;
}

double back_scarp(const SurfaceProfile& p, double x_from, double x_to, double width, double angle_deg) {
  const Size n = p.height.size();
  const Size apart = std::max<Size>(1, static_cast<Size>(std::lround(width / p.bin)));
  const double least_drop = static_cast<double>(apart) * p.bin * std::tan(angle_deg * M_PI / 180.0);
  for (Size k = 0; k + apart < n; ++k) {
    if (p.x(k) < x_from) continue;
    if (p.x(k + apart) > x_to) break;
    // An empty bin (NaN: no ground) fails the comparison: no face there.
    if (p.height[k] - p.height[k + apart] >= least_drop) return p.x(k);
  }
  return std::nan("");
}

std::vector<Collapse> find_collapses(const std::vector<double>& time, const std::vector<double>& raw,
                                     double fraction, double separation, double window) {
  std::vector<Collapse> peaks;
  if (raw.empty()) return peaks;
  std::vector<double> kinetic(raw.size());
  for (Size k = 0, lo = 0, hi = 0; k < raw.size(); ++k) {  // centred moving average
    while (time[lo] < time[k] - 0.5 * window) ++lo;
    while (hi + 1 < raw.size() && time[hi + 1] <= time[k] + 0.5 * window) ++hi;
    double sum = 0;
    for (Size q = lo; q <= hi; ++q) sum += raw[q];
    kinetic[k] = sum / static_cast<double>(hi - lo + 1);
  }
  const double largest = *std::max_element(kinetic.begin(), kinetic.end());
  if (!(largest > 0)) return peaks;
  double valley = std::numeric_limits<double>::infinity();  // lowest value since the last peak
  for (Size k = 0; k < kinetic.size(); ++k) {
    const double e = kinetic[k];
    valley = std::min(valley, e);
    const bool local_max = (k == 0 || e >= kinetic[k - 1]) && (k + 1 == kinetic.size() || e > kinetic[k + 1]);
    if (!local_max || e < fraction * largest) continue;
    if (!peaks.empty()) {
      Collapse& last = peaks.back();
      const bool distinct = time[k] - last.time >= separation && valley <= 0.5 * std::min(last.kinetic_energy, e);
      if (!distinct) {
        if (e > last.kinetic_energy) last = {time[k], e}, valley = e;  // the same collapse, a higher peak
        continue;
      }
    }
    peaks.push_back({time[k], e});
    valley = e;
  }
  return peaks;
}

void attach_retrogression(std::vector<Collapse>& collapses, const std::vector<double>& time,
                          const std::vector<double>& retrogression) {
  double before = 0;
  for (auto& c : collapses) {
    const auto k = static_cast<Size>(std::lower_bound(time.begin(), time.end(), c.time - 1e-12) - time.begin());
    c.retrogression = k < retrogression.size() ? retrogression[k] : std::nan("");
    c.added = c.retrogression - before;
    if (!std::isnan(c.retrogression)) before = c.retrogression;
  }
}

std::vector<RetrogressionStage> retrogression_stages(const std::vector<double>& time,
                                                     const std::vector<double>& retrogression, double pause,
                                                     double min_retreat) {
  std::vector<RetrogressionStage> stages;
  double scarp = std::nan(""), last_advance = 0;
  for (Size k = 0; k < time.size() && k < retrogression.size(); ++k) {
    const double r = retrogression[k];
    if (std::isnan(r)) continue;
    if (std::isnan(scarp)) {  // the first movement opens the first stage
      stages.push_back({time[k], time[k], r, r});
    } else if (r > scarp) {
      if (time[k] - last_advance >= pause) stages.push_back({time[k], time[k], scarp, r});  // after a standstill
      stages.back().end = time[k];
      stages.back().to = r;
    } else {
      continue;  // the scarp stands still
    }
    scarp = r;
    last_advance = time[k];
  }
  std::erase_if(stages, [&](const RetrogressionStage& s) { return s.to - s.from < min_retreat; });
  return stages;
}

}  // namespace periporo
