// Initial (in-situ) stress: a Kirchhoff stress given per point in the reference
// configuration, handed to each material to encode in its state (docs/theory.md 6.4: for
// the multiplicative models, b^e_0 from the principal elastic log strains of tau_0).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// Geostatic field (docs/theory.md 6.4), tension positive: sigma_v = -rho g (H(x) - y) below
// the ground surface H(x) (zero above it), sigma_h = K0 sigma_v on the horizontal axes.
// The vertical axis is y in 2D and z in 3D; H(x) is piecewise linear through
// `surface` (x, H) pairs sorted by x, constant beyond its ends (in 3D the same for
// every y: a section extruded along y).
// With water_density > 0 the field is the total stress of a saturated soil with a water
// table at the ground surface (an undrained total-stress analysis): pore pressure
// u = rho_w g depth, K0 acts on the effective stresses, sigma_h = K0 (sigma_v + u) - u.
struct GeostaticStress {
  double gravity = 9.81;  // m/s^2
  double k0 = 0.5;
  double water_density = 0;  // kg/m^3; 0: dry (sigma_h = K0 sigma_v)
  // The material carries the effective stress sigma' = sigma + u 1 (a pore-fluid field
  // carries u), instead of the total stress of an undrained total-stress analysis.
  bool effective = false;
  std::vector<std::pair<double, double>> surface;  // (x, H)

  double surface_height(double x) const;
  // tau_0 at reference position X of a material of density rho.
  Mat3 kirchhoff(const Vec3& X, double density, int dimension) const;
};

// Encodes tau_0 in the state of each integration point of the listed points: at the
// point itself, or on bonds at the bond's midpoint, for every bond whose ends of that
// material are all listed. Returns an empty string, or the first complaint of a material
// (not supported, not admissible) naming the place.
// `field` gives tau_0 at a reference position for a material of a density.
using InitialStressField = std::function<Mat3(const Vec3& X, double density)>;
std::string apply_initial_stress(Model& m, const std::vector<Index>& points, const InitialStressField& field);

}  // namespace periporo
