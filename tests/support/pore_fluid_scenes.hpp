// Scenes with the pore_fluid plugin for tests and studies: a block of one elastic
// material with <fields><field type="pore_fluid" {field}/></fields>. Placeholders as in
// block_scene (scene_fixture.hpp), plus {field} (the field's attributes) and {extra}
// (regions, conditions, outputs).
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "placeholders.hpp"

namespace periporo::testing {

inline std::string fluid_block_scene(int dimension, const std::map<std::string, std::string>& values = {}) {
  std::map<std::string, std::string> v = {
      {"spacing", "0.1"}, {"ratio", "3.015"}, {"jitter", "0"}, {"material", "hencky_elastic"},
      {"bulk", "1e7"}, {"shear", "6e6"}, {"density", "2000"}, {"stabilization", "0.5"},
      {"lower", dimension == 2 ? "0 0" : "0 0 0"}, {"upper", dimension == 2 ? "1 1" : "1 1 1"},
      {"end_time", "0"}, {"time_step", "auto"}, {"damping", "damping=\"none\""}, {"formulation", ""},
      {"field", "permeability=\"1e-12\" biot_modulus=\"1e8\""}, {"extra", ""}};
  for (const auto& [key, value] : values) v[key] = value;
  const std::string formulation = v["formulation"].empty() ? "  <stabilization coefficient=\"{stabilization}\"/>\n"
                                                            : "  <correspondence type=\"{formulation}\"/>\n";
  const std::string text =
      "<periporo dimension=\"" + std::to_string(dimension) + "\">\n"
      "  <plugins><plugin name=\"elastic\"/><plugin name=\"pore_fluid\"/></plugins>\n"
      "  <discretization spacing=\"{spacing}\" horizon_ratio=\"{ratio}\" partial_volume=\"linear\" jitter=\"{jitter}\"/>\n"
      "  <influence type=\"constant\"/>\n" + formulation +
      "  <materials><material name=\"soil\" type=\"{material}\" density=\"{density}\" "
      "bulk_modulus=\"{bulk}\" shear_modulus=\"{shear}\"/></materials>\n"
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

}  // namespace periporo::testing
