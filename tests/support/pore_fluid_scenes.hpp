// Scenes with the pore_fluid plugin for tests and studies: a block of one elastic
// material with <fields><field type="pore_fluid" {field}/></fields>. Placeholders as in
// block_scene (scene_fixture.hpp), plus {field} (the field's attributes), {extra}
// (regions, conditions, outputs), {plugin} (the material's plugin, default elastic) and
// {material_extra} (more attributes of the material).
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "periporo/interfaces/integrator.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/simulation.hpp"
#include "placeholders.hpp"

namespace periporo::testing {

inline std::vector<double>& pressure(Model& m) { return m.extra_fields.at("pore_pressure").values; }

// The fluid's inflow rate (1/V_i) sum_j q_ij per point for the head now in the model, by
// one advance of length h at rest (F unchanged: no volume change): Delta p = M h rate.
// The pressure is put back.
inline std::vector<double> inflow_rate(Model& m, double biot_modulus, double h) {
  const std::vector<double> before = pressure(m);
  m.fields.at(0)->advance(m, h);
  std::vector<double> rate(before.size());
  for (Size i = 0; i < rate.size(); ++i) rate[i] = (pressure(m)[i] - before[i]) / (biot_modulus * h);
  pressure(m) = before;
  return rate;
}

inline std::string fluid_block_scene(int dimension, const std::map<std::string, std::string>& values = {}) {
  std::map<std::string, std::string> v = {
      {"spacing", "0.1"}, {"ratio", "3.015"}, {"jitter", "0"}, {"material", "hencky_elastic"},
      {"bulk", "1e7"}, {"shear", "6e6"}, {"density", "2000"}, {"stabilization", "0.5"},
      {"lower", dimension == 2 ? "0 0" : "0 0 0"}, {"upper", dimension == 2 ? "1 1" : "1 1 1"},
      {"end_time", "0"}, {"time_step", "auto"}, {"damping", "damping=\"none\""}, {"formulation", ""},
      {"field", "permeability=\"1e-12\" biot_modulus=\"1e8\""}, {"extra", ""}, {"plugin", "elastic"},
      {"material_extra", ""}};
  for (const auto& [key, value] : values) v[key] = value;
  const std::string formulation = v["formulation"].empty() ? "  <stabilization coefficient=\"{stabilization}\"/>\n"
                                                            : "  <correspondence type=\"{formulation}\"/>\n";
  const std::string text =
      "<periporo dimension=\"" + std::to_string(dimension) + "\">\n"
      "  <plugins><plugin name=\"{plugin}\"/><plugin name=\"pore_fluid\"/></plugins>\n"
      "  <discretization spacing=\"{spacing}\" horizon_ratio=\"{ratio}\" partial_volume=\"linear\" jitter=\"{jitter}\"/>\n"
      "  <influence type=\"constant\"/>\n" + formulation +
      "  <materials><material name=\"soil\" type=\"{material}\" density=\"{density}\" "
      "bulk_modulus=\"{bulk}\" shear_modulus=\"{shear}\" {material_extra}/></materials>\n"
      "  <bodies><body material=\"soil\"><box lower=\"{lower}\" upper=\"{upper}\"/></body></bodies>\n"
      "  <fields><field type=\"pore_fluid\" {field}/></fields>\n"
      "  <integrator type=\"explicit_newmark\" {damping} time_step=\"{time_step}\" end_time=\"{end_time}\"/>\n"
      "{extra}</periporo>\n";
  return substitute(substitute(text, v), v);
}

// Terzaghi's one-dimensional consolidation (docs/verification.md, "Terzaghi"): a soil
// layer 2H thick (H = 1 m), drained and loaded by `load` on both faces, so that by
// symmetry each half is Terzaghi's layer on an impermeable base, with no fixed base whose
// nonlocal surface layer would disturb the undrained state. Lateral motion held
// (one-dimensional strain), 1 m wide; equal and opposite loads, so the column needs no
// vertical support. Each drained face is a layer of three rows outside the soil (a
// horizon of 3.015 dx), held at p = 0 or, with `reflect`, at the odd reflection of the
// soil across the face. Quasi-static: the density is lowered to 20 kg/m^3 and the mass
// damping is near critical for the first mode (2 omega_1 = 3440 1/s), so that the
// undrained response settles by T_v = 0.005; the damping's drag on the settling is below
// 0.6 % of the load.
struct Terzaghi {
  double bulk = 6.6666666666666667e6, shear = 4e6;               // K_v = K + 4G/3 = 1.2e7 Pa
  double biot_modulus = 1.2e7, load = 1e4, consolidation = 1.0;  // M, Pa; c_v, m^2/s
  double constrained() const { return bulk + 4 * shear / 3; }
  double initial_pressure() const { return biot_modulus / (constrained() + biot_modulus) * load; }  // p0
  // k/mu_f = c_v S, storage S = 1/M + alpha^2/K_v (alpha = 1).
  double mobility() const { return consolidation * (1 / biot_modulus + 1 / constrained()); }
  // p / p0 at distance Z (over H) from the drained face at time t (T_v = c_v t / H^2):
  // sum_m 2/M_m sin(M_m Z) exp(-M_m^2 T_v), M_m = pi (2m + 1)/2.
  double pressure(double Z, double t) const {
    double sum = 0;
    for (int k = 0; k < 400; ++k) {
      const double Mk = std::numbers::pi * (2 * k + 1) / 2;
      sum += 2 / Mk * std::sin(Mk * Z) * std::exp(-Mk * Mk * consolidation * t);
    }
    return sum;
  }
};

// A number as scene text, to the last digit (a scene must carry exactly the value the test uses).
inline std::string exact_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

inline std::string terzaghi_scene(const Terzaghi& t, int N, bool reflect) {
  const double dx = 1.0 / N, layer = 3 * dx;
  const std::string face_top = reflect ? " face_point=\"0 2\" face_normal=\"0 1\"" : "";
  const std::string face_bottom = reflect ? " face_point=\"0 0\" face_normal=\"0 -1\"" : "";
  const std::string extra =
      "<regions>\n"
      " <region name=\"drained_top\"><box lower=\"-1 2\" upper=\"2 3\"/></region>\n"
      " <region name=\"drained_bottom\"><box lower=\"-1 -1\" upper=\"2 0\"/></region>\n"
      " <region name=\"top\"><box lower=\"-1 " + exact_text(2 + layer - dx) + "\" upper=\"2 3\"/></region>\n"
      " <region name=\"bottom\"><box lower=\"-1 -1\" upper=\"2 " + exact_text(-layer + dx) + "\"/></region>\n"
      "</regions>\n<boundary_conditions>\n"
      " <boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>\n"
      " <boundary type=\"traction\" region=\"top\" traction=\"0 -" + exact_text(t.load) + "\"/>\n"
      " <boundary type=\"traction\" region=\"bottom\" traction=\"0 " + exact_text(t.load) + "\"/>\n"
      " <boundary type=\"pore_pressure\" region=\"drained_top\" pressure=\"0\"" + face_top + "/>\n"
      " <boundary type=\"pore_pressure\" region=\"drained_bottom\" pressure=\"0\"" + face_bottom + "/>\n"
      "</boundary_conditions>\n";
  return fluid_block_scene(
      2, {{"spacing", exact_text(dx)}, {"lower", "0 " + exact_text(-layer)}, {"upper", "1 " + exact_text(2 + layer)},
          {"bulk", exact_text(t.bulk)}, {"shear", exact_text(t.shear)}, {"density", "20"},
          {"damping", "damping=\"mass\" damping_coefficient=\"3440\""},
          {"field", "permeability=\"" + exact_text(t.mobility() * 1e-3) + "\" biot_modulus=\"" + exact_text(t.biot_modulus) + "\""},
          {"extra", extra}});
}


// Mandel's problem (docs/verification.md, "Mandel"): a plane-strain specimen 2a wide
// between rigid, frictionless, impervious platens under a total force 2F (per unit
// thickness), drained at x = +-a. The pore pressure at the centre (Abousleiman et al.
// 1996; Detournay and Cheng 1993):
//   p(0, t) = 2 F B (1 + nu_u) / (3a) sum_n sin(a_n) / (a_n - sin(a_n) cos(a_n)) (1 - cos(a_n)) exp(-a_n^2 c t / a^2),
// a_n the positive roots of tan(a) = (1 - nu)/(nu_u - nu) a, c = (k/mu_f) / (1/M + alpha^2/(K + 4G/3)).
// Its value at t = 0 is the undrained F B (1 + nu_u) / (3a); it first rises above it (the
// Mandel-Cryer effect), then decays.
struct Mandel {
  double K = 1e7, G = 6e6, M = 2e7, alpha = 1, a = 1, F = 1e4, c = 1;  // F per unit thickness: 2F in all
  double undrained_bulk() const { return K + alpha * alpha * M; }
  double B() const { return alpha * M / undrained_bulk(); }
  static double poisson(double bulk, double shear) { return (3 * bulk - 2 * shear) / (2 * (3 * bulk + shear)); }
  double nu() const { return poisson(K, G); }
  double nu_u() const { return poisson(undrained_bulk(), G); }
  double mobility() const { return c * (1 / M + alpha * alpha / (K + 4 * G / 3)); }
  double initial() const { return F * B() * (1 + nu_u()) / (3 * a); }
  double centre_pressure(double t) const {
    const double C = (1 - nu()) / (nu_u() - nu());
    double sum = 0;
    for (int n = 0; n < 200; ++n) {
      // The root in (n pi, n pi + pi/2), by bisection (tan(x) - C x changes sign there once).
      double lo = n * std::numbers::pi + (n == 0 ? 1e-6 : 1e-12), hi = n * std::numbers::pi + std::numbers::pi / 2 - 1e-12;
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (std::tan(mid) - C * mid < 0 ? lo : hi) = mid;
      }
      const double r = 0.5 * (lo + hi);
      sum += std::sin(r) / (r - std::sin(r) * std::cos(r)) * (1 - std::cos(r)) * std::exp(-r * r * c * t / (a * a));
    }
    return 2 * F * B() * (1 + nu_u()) / (3 * a) * sum;
  }
};

// The half above the symmetry plane y = 0 (a = 1, height 1: specimen 2 x 2), N points
// across a. Quasi-static: density 20, mass damping near critical for the first axial mode
// (2 omega_1 = pi c_p / h with the undrained P-wave speed 1378 m/s and h = 1 m). The
// drained sides, with `mirror`: drained_face conditions at x = +-a, and impervious_face
// conditions on the symmetry plane and under the platen (modules/pore_fluid/mirror_face.hpp);
// without: the outermost columns held at p = 0 (pore_pressure), whose effective face lies
// about a spacing inside x = +-a.
// `solid` overrides fluid_block_scene's values (formulation, stabilization).
inline std::string mandel_scene(const Mandel& problem, int N, bool mirror,
                                const std::map<std::string, std::string>& solid = {}) {
  const double dx = 1.0 / N;
  const std::string drained =
      mirror ? " <boundary type=\"drained_face\" region=\"all\" face_point=\"-1 0\" face_normal=\"-1 0\"/>\n"
               " <boundary type=\"drained_face\" region=\"all\" face_point=\"1 0\" face_normal=\"1 0\"/>\n"
               " <boundary type=\"impervious_face\" region=\"all\" face_point=\"0 0\" face_normal=\"0 -1\"/>\n"
               " <boundary type=\"impervious_face\" region=\"all\" face_point=\"0 1\" face_normal=\"0 1\"/>\n"
             : " <boundary type=\"pore_pressure\" region=\"left\" pressure=\"0\"/>\n"
               " <boundary type=\"pore_pressure\" region=\"right\" pressure=\"0\"/>\n";
  const std::string extra =
      "<regions>\n"
      " <region name=\"platen\"><box lower=\"-2 " + exact_text(1 - dx) + "\" upper=\"2 2\"/></region>\n"
      " <region name=\"symmetry\"><box lower=\"-2 -1\" upper=\"2 " + exact_text(dx) + "\"/></region>\n"
      " <region name=\"left\"><box lower=\"-2 -1\" upper=\"" + exact_text(-1 + dx) + " 2\"/></region>\n"
      " <region name=\"right\"><box lower=\"" + exact_text(1 - dx) + " -1\" upper=\"2 2\"/></region>\n"
      "</regions>\n<boundary_conditions>\n"
      " <boundary type=\"rigid_platen\" region=\"platen\" component=\"y\" force=\"" + exact_text(-2 * problem.F) + "\"/>\n"
      " <boundary type=\"prescribed_displacement\" region=\"symmetry\" component=\"y\" value=\"0\"/>\n" +
      drained + "</boundary_conditions>\n";
  std::map<std::string, std::string> values = {
      {"spacing", exact_text(dx)}, {"lower", "-1 0"}, {"upper", "1 1"}, {"bulk", exact_text(problem.K)},
      {"shear", exact_text(problem.G)}, {"density", "20"},
      {"damping", "damping=\"mass\" damping_coefficient=\"4330\""},
      {"field", "permeability=\"" + exact_text(problem.mobility() * 1e-3) + "\" biot_modulus=\"" + exact_text(problem.M) + "\""},
      {"extra", extra}};
  for (const auto& [key, value] : solid) values[key] = value;
  return fluid_block_scene(2, values);
}

// The centre pressure of a built Mandel scene at the times given: the mean over the two
// columns next to x = 0 and the rows at least a horizon from the platen and the symmetry
// plane. Empty if the scene has no such point.
inline std::vector<double> mandel_centre_history(Simulation& sim, const std::vector<double>& times) {
  Model& m = sim.model;
  const auto& p = m.extra_fields.at("pore_pressure").values;
  std::vector<Index> centre;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1];
    if (std::abs(x) < m.spacing && y > m.horizon && y < 1 - m.horizon) centre.push_back(static_cast<Index>(i));
  }
  std::vector<double> result;
  if (centre.empty()) return result;
  sim.integrator->initialize(m);
  for (double t : times) {
    while (m.time < t - 0.5 * sim.time_step) sim.integrator->step(m, sim.time_step);
    double sum = 0;
    for (Index i : centre) sum += p[i];
    result.push_back(sum / static_cast<double>(centre.size()));
  }
  return result;
}

}  // namespace periporo::testing
