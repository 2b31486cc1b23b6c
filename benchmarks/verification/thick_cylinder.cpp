// Thick-walled cylinder (docs/theory.md 8.8): the full annulus a = 1 m <= r <= b = 2 m in
// plane strain with a follower pressure p on the one-cell ring at r = a (radial normals).
// No symmetry constraints are needed; the load is self-equilibrated.
//  - Lame (small-strain linear elasticity): sigma_r = A - B/r^2, sigma_t = A + B/r^2,
//    A = p a^2/(b^2 - a^2), B = p a^2 b^2/(b^2 - a^2).
//  - Hill (von Mises = Drucker-Prager with a1 = 0, a2 = sqrt 3, k = c): the plastic zone
//    a <= r <= rho with p = k (1 - rho^2/b^2 + 2 ln(rho/a)) (exact for Tresca; close for
//    von Mises with compressible elasticity, docs/theory.md 8.8).
#include <cmath>

#include "discretization.hpp"
#include "periporo/simulation/simulation.hpp"

namespace periporo::verification {

namespace {

constexpr double a = 1, b = 2;

std::string cylinder_xml(const Case& c, double dx, const std::string& material, double p, double ramp,
                         double end_time, const std::string& damping) {
  return substitute(R"(<periporo dimension="2" title="thick-walled cylinder">
  <plugins><plugin name="elastic"/><plugin name="drucker_prager"/></plugins>
{discretization}  <materials>{material}</materials>
  <bodies><body material="wall"><difference><circle centre="0 0" radius="{b}"/><circle centre="0 0" radius="{a}"/></difference></body></bodies>
  <regions>
    <region name="bore"><difference><circle centre="0 0" radius="{a_dx}"/><circle centre="0 0" radius="{a}"/></difference></region>
  </regions>
  <boundary_conditions>
    <boundary type="pressure" region="bore" pressure="{p}" centre="0 0" body_side="outside" radius="{a}" time_function="smooth_ramp" ramp_time="{ramp}"/>
  </boundary_conditions>
{integrator}</periporo>
)", {{"discretization", discretization_xml(c, dx)}, {"integrator", integrator_xml(c, end_time, damping)},
     {"material", material}, {"a", number(a)}, {"b", number(b)}, {"a_dx", number(a + dx)}, {"p", number(p)},
     {"ramp", number(ramp)}});
}

double radius(const Model& m, Index i) {
  return std::hypot(m.reference_position[2 * i], m.reference_position[2 * i + 1]);
}

// sigma_r and sigma_theta of point i (small strain: P = sigma).
std::pair<double, double> polar_stress(const Model& m, Index i) {
  const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1], r = std::hypot(x, y);
  const double cs = x / r, sn = y / r;
  const Mat3& s = m.piola_stress[i];
  const double sxx = s(0, 0), syy = s(1, 1), sxy = 0.5 * (s(0, 1) + s(1, 0));
  return {sxx * cs * cs + syy * sn * sn + 2 * sxy * cs * sn, sxx * sn * sn + syy * cs * cs - 2 * sxy * cs * sn};
}

}  // namespace

Outcome lame_cylinder(const Case& c) {
  const double E = 1e8, nu = c.poisson, p = 1e5;
  const double dx = (b - a) / c.resolution;
  const std::string material = "<material name=\"wall\" type=\"linear_elastic\" density=\"1000\" youngs_modulus=\"" +
                               number(E) + "\" poisson_ratio=\"" + number(nu) + "\"/>";
  const Stopwatch clock;
  Scene scene = build_scene(cylinder_xml(c, dx, material, p, 1e-3, 1, "adaptive"), "lame_cylinder.xml");
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  std::vector<Index> outer;
  for (Size i = 0; i < m.point_count(); ++i)
    if (radius(m, static_cast<Index>(i)) > b - dx) outer.push_back(static_cast<Index>(i));
  const auto expansion = [&] {  // mean radial displacement of the outer ring
    double sum = 0;
    for (Index i : outer) {
      const double r = radius(m, i);
      sum += (m.displacement[2 * i] * m.reference_position[2 * i] + m.displacement[2 * i + 1] * m.reference_position[2 * i + 1]) / r;
    }
    return sum / static_cast<double>(outer.size());
  };
  Outcome out;
  out.problem = "lame_cylinder";
  out.measure = "RMS stress error / p";
  sim.integrator->initialize(sim.model);
  out.steps = relax(sim, expansion, 1e-7, 200, 500'000, out.converged);
  out.wall_seconds = clock.seconds();
  const double A = p * a * a / (b * b - a * a), B = p * a * a * b * b / (b * b - a * a);
  double sum = 0;
  Size n = 0;
  for (Size k = 0; k < m.point_count(); ++k) {
    const Index i = static_cast<Index>(k);
    const double r = radius(m, i);
    if (r < a + m.horizon || r > b - m.horizon) continue;
    const auto [sr, st] = polar_stress(m, i);
    sum += std::pow(sr - (A - B / (r * r)), 2) + std::pow(st - (A + B / (r * r)), 2);
    ++n;
  }
  out.error = std::sqrt(sum / (2.0 * static_cast<double>(n))) / p;
  // The outer-ring radial displacement, as a second look: u_r(b) = (1+nu)/E [(1-2nu) A b + B/b].
  out.analytic = (1 + nu) / E * ((1 - 2 * nu) * A * b + B / b);
  out.computed = expansion();
  out.measure = "RMS stress error / p (computed/analytic: u_r(b), m)";
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

Outcome hill_cylinder(const Case& c) {
  const double E = 1e8, nu = c.poisson, k = 1e5, p = 1.2 * k;
  const double dx = (b - a) / c.resolution;
  const std::string material =
      "<material name=\"wall\" type=\"drucker_prager\" density=\"1000\" youngs_modulus=\"" + number(E) +
      "\" poisson_ratio=\"" + number(nu) + "\" cohesion=\"" + number(k) + "\" a1=\"0\" a2=\"1.7320508075688772\" a3=\"0\"/>";
  const Stopwatch clock;
  // The pressure rises over 0.2 s (about 20 wall transit times), then holds.
  Scene scene = build_scene(cylinder_xml(c, dx, material, p, 0.2, 1, "adaptive"), "hill_cylinder.xml");
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  const auto& field = m.materials[0];
  const auto plastic_radius = [&] {
    // Mean over 64 angular sectors of the largest radius with plastic strain.
    std::vector<double> outer(64, a);
    std::vector<double> values(m.point_count(), 0.0);
    m.material_output(0, 0, values);  // per point, either formulation
    for (const Index i : field.points) {
      if (values[i] < 1e-6) continue;
      const double angle = std::atan2(m.reference_position[2 * i + 1], m.reference_position[2 * i]);
      const auto s = static_cast<Size>((angle + M_PI) / (2 * M_PI) * 64) % 64;
      outer[s] = std::max(outer[s], radius(m, i));
    }
    double sum = 0;
    for (double r : outer) sum += r;
    return sum / 64.0;
  };
  Outcome out;
  out.problem = "hill_cylinder";
  out.measure = "plastic radius (m); error relative to b - a";
  // Run through the ramp at the scene's step, then relax.
  sim.integrator->initialize(sim.model);
  while (sim.model.time < 0.2) {
    sim.integrator->step(sim.model, sim.time_step);
    ++out.steps;
  }
  out.steps += relax(sim, plastic_radius, 1e-9, 500, 200'000, out.converged);
  out.wall_seconds = clock.seconds();
  // Hill's rho from p = k (1 - rho^2/b^2 + 2 ln(rho/a)) by bisection.
  double lo = a, hi = b;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (k * (1 - mid * mid / (b * b) + 2 * std::log(mid / a)) < p ? lo : hi) = mid;
  }
  out.analytic = 0.5 * (lo + hi);
  out.computed = plastic_radius() + 0.5 * dx;  // the zone ends half a cell beyond its last point
  out.error = std::abs(out.computed - out.analytic) / (b - a);
  out.points = m.point_count();
  out.bonds = m.bonds.neighbor.size();
  return out;
}

}  // namespace periporo::verification
