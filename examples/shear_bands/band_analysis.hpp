// Measurements of the biaxial shear-band example, shared by its test and its study
// program: the loading curve (top platen reaction against platen displacement), peak
// and softening, localisation of the equivalent plastic shear strain, the inclination
// and width of the two conjugate bands, and the sign of the second-order work in them.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "periporo/simulation/model.hpp"

namespace periporo::shear_bands {

struct LoadPoint {
  double displacement;  // platen displacement, positive downward (m)
  double force;         // platen reaction, positive in compression (N per m thickness)
};

struct Band {
  double angle_deg = 0;  // inclination from the horizontal (minor principal stress direction)
  double width = 0;      // 2.355 x weighted standard deviation across the band (m)
  std::size_t points = 0;
};

struct Report {
  double peak_force = 0, peak_displacement = 0;
  double final_force = 0, final_displacement = 0;
  double softening = 0;  // (peak - final) / peak
  double max_strain = 0, mean_strain = 0;
  Band rising, falling;  // band through bottom-left/top-right, and top-left/bottom-right
  // The same bands in the reference configuration: a band is a material line, so this
  // inclination does not turn as the specimen shortens and widens.
  Band rising_reference, falling_reference;
  // Mean second-order work (the field given) on the band arms and outside the bands, and
  // the fraction of band-arm points where it is negative.
  double w2_band = 0, w2_outside = 0;
  double w2_negative_fraction_band = 0;
};

// Values of a material output field (NaN for points of other materials).
inline std::vector<double> material_field(const Model& m, const std::string& name) {
  std::vector<double> out(m.point_count(), std::numeric_limits<double>::quiet_NaN());
  for (Size k = 0; k < m.materials.size(); ++k) {
    const auto fields = m.materials[k].model->output_fields();
    for (std::size_t f = 0; f < fields.size(); ++f)
      if (fields[f].name == name) m.material_output(k, f, out);
  }
  return out;
}

// A band through the centre of the specimen: its inclination is the angle (from the
// horizontal) of the line through the centre along which the mean plastic strain is
// largest (a ridge search over 20-85 deg in 0.1 deg steps); its width is the full width at
// half maximum of the strain profile across that line. `d` are positions relative to the
// centre of the points of one pair of opposite quadrants (the arms of one band), `sign`
// +1 for the rising band, -1 for the falling one.
inline Band fit_band(const std::vector<Eigen::Vector2d>& d, const std::vector<double>& strain, int sign,
                     double spacing) {
  Band b;
  b.points = d.size();
  if (d.size() < 3) return b;
  // Mean strain near the line, weighted by a Gaussian of the distance (standard deviation
  // 1.5 dx): a smooth function of theta, so its maximum does not jump between lattice rows.
  auto profile_mean = [&](double theta, double sigma) {
    const Eigen::Vector2d normal(-std::sin(theta), sign * std::cos(theta));
    double sum = 0, weights = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double distance = d[k].dot(normal) / sigma;
      const double w = std::exp(-0.5 * distance * distance);
      sum += w * strain[k];
      weights += w;
    }
    return weights > 0 ? sum / weights : 0.0;
  };
  double best = -1, best_theta = 0;
  for (double deg = 20; deg <= 85; deg += 0.1) {
    const double theta = deg * std::numbers::pi / 180.0, mean = profile_mean(theta, 1.5 * spacing);
    if (mean > best) {
      best = mean;
      best_theta = theta;
    }
  }
  b.angle_deg = best_theta * 180.0 / std::numbers::pi;
  // Profile across the band in bins of one spacing.
  const Eigen::Vector2d normal(-std::sin(best_theta), sign * std::cos(best_theta));
  const int bins = 60;
  std::vector<double> sum(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const int bin = static_cast<int>(std::floor(d[k].dot(normal) / spacing)) + bins / 2;
    if (bin < 0 || bin >= bins) continue;
    sum[bin] += strain[k];
    ++count[bin];
  }
  double hi = 0, lo = 1e300;
  for (int k = 0; k < bins; ++k)
    if (count[k]) {
      hi = std::max(hi, sum[k] / count[k]);
      lo = std::min(lo, sum[k] / count[k]);
    }
  int above = 0;
  for (int k = 0; k < bins; ++k)
    if (count[k] && sum[k] / count[k] >= 0.5 * (hi + lo)) ++above;
  b.width = above * spacing;
  return b;
}

// Analyses the specimen points (reference y in [0, height]) at the end of a run.
inline Report analyse(const Model& m, const std::vector<LoadPoint>& curve, double width, double height,
                      const std::vector<double>* second_order_work = nullptr) {
  Report r;
  for (const auto& c : curve)
    if (c.force > r.peak_force) {
      r.peak_force = c.force;
      r.peak_displacement = c.displacement;
    }
  if (!curve.empty()) {
    r.final_force = curve.back().force;
    r.final_displacement = curve.back().displacement;
  }
  r.softening = r.peak_force > 0 ? (r.peak_force - r.final_force) / r.peak_force : 0;

  const std::vector<double> strain = material_field(m, "equivalent_plastic_shear_strain");
  std::vector<Size> specimen;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double Y = m.reference_position[2 * i + 1];
    if (Y > 0 && Y < height && std::isfinite(strain[i])) specimen.push_back(i);
  }
  double sum = 0;
  for (Size i : specimen) {
    sum += strain[i];
    r.max_strain = std::max(r.max_strain, strain[i]);
  }
  r.mean_strain = sum / double(specimen.size());
  // Band points: strain above the 80th percentile, away from the central crossing.
  std::vector<double> sorted;
  for (Size i : specimen) sorted.push_back(strain[i]);
  std::sort(sorted.begin(), sorted.end());
  const double threshold = sorted[static_cast<Size>(0.8 * double(sorted.size()))];
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (Size i : specimen) centre += Eigen::Vector2d(m.position[2 * i], m.position[2 * i + 1]);
  centre /= double(specimen.size());
  std::vector<Eigen::Vector2d> rising, falling, rising_reference, falling_reference;
  std::vector<double> w_rising, w_falling, w_rising_reference, w_falling_reference;
  const double spacing = m.spacing;
  double w2_in = 0, w2_out = 0;
  Size n_in = 0, n_out = 0, negative_in = 0;
  for (Size i : specimen) {
    const Eigen::Vector2d x(m.position[2 * i], m.position[2 * i + 1]);
    const Eigen::Vector2d d = x - centre;
    const bool in_band = strain[i] >= threshold;
    // Arms of the X only: away from the crossing and from the platens (where the bands
    // bend into the rough contact). The second-order work is counted on the arms too:
    // the crossing is compressed by both bands.
    const double Y = m.reference_position[2 * i + 1];
    const bool on_arm = d.norm() >= 0.2 * width && Y >= 0.1 * height && Y <= 0.9 * height;
    if (second_order_work && (on_arm || !in_band)) {
      const double w2 = (*second_order_work)[i];
      if (in_band) {
        w2_in += w2;
        ++n_in;
        negative_in += w2 < 0;
      } else {
        w2_out += w2;
        ++n_out;
      }
    }
    if (!on_arm) continue;
    (d.x() * d.y() > 0 ? rising : falling).push_back(d);
    (d.x() * d.y() > 0 ? w_rising : w_falling).push_back(strain[i]);
    const Eigen::Vector2d D(m.reference_position[2 * i] - 0.5 * width, Y - 0.5 * height);
    (D.x() * D.y() > 0 ? rising_reference : falling_reference).push_back(D);
    (D.x() * D.y() > 0 ? w_rising_reference : w_falling_reference).push_back(strain[i]);
  }
  r.rising_reference = fit_band(rising_reference, w_rising_reference, +1, spacing);
  r.falling_reference = fit_band(falling_reference, w_falling_reference, -1, spacing);
  r.rising = fit_band(rising, w_rising, +1, spacing);
  r.falling = fit_band(falling, w_falling, -1, spacing);
  if (n_in) {
    r.w2_band = w2_in / double(n_in);
    r.w2_negative_fraction_band = double(negative_in) / double(n_in);
  }
  if (n_out) r.w2_outside = w2_out / double(n_out);
  return r;
}

// Homogeneous plane-strain estimate of the peak axial stress: Mohr-Coulomb failure with
// the minor principal stress equal to the confinement p0 (compression positive):
// sigma_1 = (p0 (1 + sin phi) + 2 c cos phi) / (1 - sin phi).
inline double mohr_coulomb_peak_stress(double p0, double cohesion, double friction_deg) {
  const double phi = friction_deg * std::numbers::pi / 180.0;
  return (p0 * (1 + std::sin(phi)) + 2 * cohesion * std::cos(phi)) / (1 - std::sin(phi));
}

}  // namespace periporo::shear_bands
