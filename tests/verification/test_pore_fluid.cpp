// The pore_fluid plugin (docs/theory.md 9) against closed forms: the nonlocal Darcy
// operator on linear and quadratic heads, conservation of the fluid in a closed body,
// the undrained response (Skempton's B), Terzaghi's consolidation, restart and threads.
#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "periporo/base/parallel.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/constitutive/loading_path.hpp"
#include "periporo/constitutive/material_point.hpp"
#include "periporo/interfaces/integrator.hpp"
#include "periporo/mechanics/stable_time_step.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/simulation.hpp"
#include "material_fixture.hpp"
#include "placeholders.hpp"
#include "scene_fixture.hpp"
#include "pore_fluid_scenes.hpp"

using namespace periporo;
using periporo::testing::fluid_block_scene;
using periporo::testing::inflow_rate;
using periporo::testing::pressure;
using periporo::testing::exact_text;

TEST_CASE("nonlocal Darcy: a linear head gives the exact Darcy velocity everywhere and no exchange inside, "
          "a quadratic head the exact Laplacian inside, a hydrostatic head no flow anywhere") {
  const double mobility = 1e-12 / 1e-3, M = 1e8;
  for (int D : {2, 3}) {
    for (const char* jitter : {"0", "0.1", "0.3"}) {
      INFO("dimension " << D << ", jitter " << jitter);
      testing::Environment env;
      Scene scene = env.build(fluid_block_scene(D, {{"jitter", jitter}, {"upper", D == 2 ? "2 2" : "1.5 1.5 1.5"},
                                                    {"field", "permeability=\"1e-12\" biot_modulus=\"1e8\""}}));
      Model& m = scene.simulation->model;
      const Size n = m.point_count();
      const double g[3] = {3e3, -2e3, 1e3};  // Pa/m
      for (Size i = 0; i < n; ++i) {
        double linear = 0;
        for (int d = 0; d < D; ++d) linear += g[d] * m.reference_position[static_cast<Size>(D) * i + static_cast<Size>(d)];
        pressure(m)[i] = 5e4 + linear;
      }
      m.fields.at(0)->update_outputs(m);
      const auto& velocity = m.extra_fields.at("darcy_velocity").values;
      double worst_velocity = 0;
      const double scale = mobility * std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      for (Size i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d)
          worst_velocity = std::max(worst_velocity, std::abs(velocity[3 * i + static_cast<Size>(d)] + mobility * g[d]) / scale);
      CHECK(worst_velocity < 1e-12);

      const Vec3 lower = Vec3::Zero(), upper = D == 2 ? Vec3(2, 2, 0) : Vec3(1.5, 1.5, 1.5);
      const double h = 1e-3;  // below the flow's stable step: one sub-step
      std::vector<double> rate = inflow_rate(m, M, h);
      // Inside: 2 horizons from the surface (the calibration c_j of the neighbours).
      double worst_linear = 0;
      Size interior = 0;
      for (Size i = 0; i < n; ++i)
        if (testing::is_interior(m, static_cast<Index>(i), 2 * m.horizon, lower, upper))
          worst_linear = std::max(worst_linear, std::abs(rate[i]) * m.horizon / scale), ++interior;
      REQUIRE(interior > 0);
      // A quadratic head p = 1/2 x.Hx: (k/mu) tr H inside.
      const double H[3] = {4e4, 1e4, -2e4};  // Pa/m^2, diagonal
      for (Size i = 0; i < n; ++i) {
        double q = 0;
        for (int d = 0; d < D; ++d) {
          const double x = m.reference_position[static_cast<Size>(D) * i + static_cast<Size>(d)] - 0.4;
          q += 0.5 * H[d] * x * x;
        }
        pressure(m)[i] = q;
      }
      rate = inflow_rate(m, M, h);
      const double exact = mobility * (H[0] + H[1] + (D == 3 ? H[2] : 0.0));
      double worst_quadratic = 0, mean = 0;
      for (Size i = 0; i < n; ++i)
        if (testing::is_interior(m, static_cast<Index>(i), 2 * m.horizon, lower, upper)) {
          worst_quadratic = std::max(worst_quadratic, std::abs(rate[i] - exact) / std::abs(exact));
          mean += rate[i] / static_cast<double>(interior);
        }
      if (std::string(jitter) == "0") {
        // Symmetric, isotropic families: both exact to round-off (h M rate ~ 1e-14 of p).
        CHECK(worst_linear < 1e-8);
        CHECK(worst_quadratic < 1e-6);
      } else {
        // On a jittered lattice the families are neither symmetric nor isotropic: point by
        // point the operator is not consistent (measured: up to 0.9 of the flux for a
        // linear head, 1.9 x the Laplacian), only on average over the interior.
        WARN("jittered: linear head exchange " << worst_linear << ", quadratic error " << worst_quadratic
                                               << ", interior mean " << mean / exact - 1);
        if (std::string(jitter) == "0.1") CHECK(std::abs(mean / exact - 1) < 0.05);
      }
    }
  }
}

namespace {
// sum_i V_i (p_i / M + alpha ln J_i): the fluid volume in the body (per unit thickness in
// 2D), which no step may change in a closed body.
double fluid_content(const Model& m, double biot_modulus, double alpha) {
  const auto& p = m.extra_fields.at("pore_pressure").values;
  double total = 0;
  for (Size i = 0; i < m.point_count(); ++i)
    total += m.volume[i] * (p[i] / biot_modulus + alpha * std::log(m.deformation_gradient[i].determinant()));
  return total;
}
}  // namespace

TEST_CASE("a closed body keeps its fluid to round-off while it deforms and the fluid flows") {
  // The point formulation: the fluid's volume is the points' ln J. On bonds it is the
  // bonds' (test_pore_fluid_on_bonds.cpp). Also with a permeability that follows the
  // (non-uniform) volume change: the mean of the ends' k keeps each bond symmetric.
  for (const char* law : {"", " permeability_law=\"kozeny_carman\" porosity=\"0.4\""}) {
    const char* formulation = "";
    INFO("permeability law" << (*law ? law : " constant"));
    testing::Environment env;
    Scene scene = env.build(fluid_block_scene(
        2, {{"formulation", formulation}, {"jitter", "0.2"},
            {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\" biot_coefficient=\"0.9\"" + std::string(law) + " "
                      "initial_pressure=\"2e4 * sin(3 * x) * cos(2 * y)\" gravity=\"0 -9.81\""},
            {"extra", "<initial_velocity vx=\"0.5 * sin(5 * y)\" vy=\"0.4 * cos(4 * x) * x\"/>\n"}}));
    Simulation& sim = *scene.simulation;
    Model& m = sim.model;
    // Each step sub-cycles the flow: its stable step is below the solid's here.
    REQUIRE(m.fields.at(0)->stable_time_step(m) < sim.time_step);
    for (const auto& [dof, v] : sim.initial_velocity) m.velocity[dof] = v;
    sim.integrator->initialize(m);
    const double start = fluid_content(m, 5e7, 0.9);
    double scale = 0;
    for (Size i = 0; i < m.point_count(); ++i) scale += m.volume[i] * std::abs(pressure(m)[i]) / 5e7;
    const std::vector<double> p0 = pressure(m);
    double worst = 0;
    for (int n = 0; n < 200; ++n) {
      sim.integrator->step(m, sim.time_step);
      worst = std::max(worst, std::abs(fluid_content(m, 5e7, 0.9) - start));
    }
    double change = 0;  // the pressure did move: flow and volume change
    for (Size i = 0; i < m.point_count(); ++i) change = std::max(change, std::abs(pressure(m)[i] - p0[i]));
    CHECK(change > 1e3);
    // Round-off: each step adds to p the ln of its J ratio, whose absolute error is about
    // the machine epsilon (the ratio is rounded), and rounds p itself: over 200 steps at
    // most 200 eps (sum V |p|/M + alpha sum V). A broken balance moves the content by about
    // 1e-3 of its scale, six orders of magnitude above this bound.
    double volume = 0;
    for (Size i = 0; i < m.point_count(); ++i) volume += m.volume[i];
    const double round_off = 200 * 2.2e-16 * (scale + 0.9 * volume);
    INFO("content change " << worst << ", round-off bound " << round_off << ", scale " << scale);
    CHECK(worst < round_off);
    CHECK(round_off < 1e-9 * scale);  // far below any real imbalance
  }
}

TEST_CASE("with no flow the response is undrained: p = -alpha M ln J, and Skempton's B from the moduli") {
  // A cube compressed by a prescribed affine motion, ramped over 40 steps. K, M, alpha
  // such that B = alpha M / (K + alpha^2 M) = 0.6 / 1.36 = 0.441; or M from porosity and
  // bulk moduli, 1/M = 0.3/1e8 + (0.6 - 0.3)/5e7 (M = 1.111e8 Pa). At strain 1e-4 the
  // total mean stress gives B; at 10 % it is K ln J / J - alpha p exactly (Hencky), which
  // holds only with the J of P = P' - alpha J p F^-T.
  const double K = 1e7, alpha = 0.6;
  struct Case {
    const char* field;
    double M, strain;
  };
  const std::vector<Case> cases = {
      {"biot_modulus=\"2e7\"", 2e7, 1e-4},
      {"biot_modulus=\"2e7\"", 2e7, 0.1},
      {"porosity=\"0.3\" fluid_bulk_modulus=\"1e8\" grain_bulk_modulus=\"5e7\"", 1 / (0.3 / 1e8 + 0.3 / 5e7), 0.1}};
  for (const Case& c : cases)
    for (const char* formulation : {"", "bond_associated"}) {
      INFO("formulation " << (*formulation ? formulation : "point") << ", " << c.field << ", strain " << c.strain);
      testing::Environment env;
      const std::string e = std::to_string(c.strain);
      Scene scene = env.build(fluid_block_scene(
          3, {{"formulation", formulation}, {"upper", "0.6 0.6 0.6"}, {"bulk", "1e7"}, {"stabilization", "0"},
              {"field", "permeability=\"0\" biot_coefficient=\"0.6\" " + std::string(c.field)},
              {"extra", "<boundary_conditions><boundary type=\"prescribed_displacement_field\" region=\"all\" "
                        "ux=\"-" + e + " * x * min(t / 0.004, 1)\" uy=\"-" + e + " * y * min(t / 0.004, 1)\" "
                        "uz=\"-" + e + " * z * min(t / 0.004, 1)\"/></boundary_conditions>\n"},
              {"time_step", "1e-4"}}));
      Simulation& sim = *scene.simulation;
      Model& m = sim.model;
      sim.integrator->initialize(m);
      for (int n = 0; n < 50; ++n) sim.integrator->step(m, 1e-4);
      m.refresh_point_stress();
      m.fields.at(0)->update_outputs(m);
      const auto& effective = m.extra_fields.at("effective_stress").values;
      const double J = std::pow(1 - c.strain, 3), M = c.M;
      double worst_p = 0, worst_b = 0, worst_mean = 0, worst_effective = 0;
      const double B = alpha * M / (K + alpha * alpha * M);
      for (Size i = 0; i < m.point_count(); ++i) {
        const double p = pressure(m)[i];
        worst_p = std::max(worst_p, std::abs(p + alpha * M * std::log(J)) / std::abs(alpha * M * std::log(J)));
        const Mat3& F = m.deformation_gradient[i];
        const double mean = (m.piola_stress[i] * F.transpose()).trace() / (3 * F.determinant());  // total, Cauchy
        worst_b = std::max(worst_b, std::abs(p / -mean - B) / B);
        const double skeleton = K * std::log(J) / J;  // Hencky: tau_mean = K ln J
        worst_mean = std::max(worst_mean, std::abs(mean - (skeleton - alpha * p)) / std::abs(skeleton));
        const double written = (effective[9 * i] + effective[9 * i + 4] + effective[9 * i + 8]) / 3;
        worst_effective = std::max(worst_effective, std::abs(written - skeleton) / std::abs(skeleton));
      }
      CHECK(worst_p < 1e-9);
      if (c.strain < 1e-3) CHECK(worst_b < 1e-3);
      CHECK(worst_mean < 1e-9);
      CHECK(worst_effective < 1e-9);
      // The undrained skeleton is stiffer: the solid's stable step is that of a dry solid
      // with the bulk modulus K + alpha^2 M.
      const std::string undrained_bulk = std::to_string(K + alpha * alpha * M);
      Scene dry = env.build(testing::block_scene(3, {{"upper", "0.6 0.6 0.6"}, {"bulk", undrained_bulk}, {"shear", "6e6"},
                                                     {"density", "2000"}, {"stabilization", "0"}, {"influence", "constant"}}));
      if (!*formulation) CHECK(stable_time_step(m) == Approx(stable_time_step(dry.simulation->model)).epsilon(1e-6));
    }
}

namespace {

// Terzaghi's layer (pore_fluid_scenes.hpp): at each T_v, max |p - p_exact| / p0 over the
// soil points of the centre column, and the error of the compression between the soil's
// outermost rows (y1 = dx/2, y2 = 2 - dx/2) over the consolidation settlement s_inf - s_0.
// Exact compression: int_{y1}^{y2} (q - alpha p(y, t)) / K_v dy (one-dimensional strain,
// the total stress q uniform), by the trapezoidal rule on 4000 intervals.
struct TerzaghiErrors {
  std::vector<double> pressure, settlement;
};
TerzaghiErrors terzaghi_errors(int N, const std::vector<double>& times, bool reflect) {
  const testing::Terzaghi problem;
  const double dx = 1.0 / N;
  testing::Environment env;
  Scene scene = env.build(testing::terzaghi_scene(problem, N, reflect));
  Simulation& sim = *scene.simulation;
  Model& m = sim.model;
  std::vector<Index> column;  // the soil points nearest x = 1/2, bottom to top
  for (Size i = 0; i < m.point_count(); ++i) {
    const double y = m.reference_position[2 * i + 1];
    if (std::abs(m.reference_position[2 * i] - (0.5 + 0.5 * dx)) < 1e-9 && y > 0 && y < 2)
      column.push_back(static_cast<Index>(i));
  }
  REQUIRE(column.size() == static_cast<Size>(2 * N));
  std::sort(column.begin(), column.end(),
            [&](Index a, Index b) { return m.reference_position[2 * a + 1] < m.reference_position[2 * b + 1]; });
  sim.integrator->initialize(m);
  TerzaghiErrors errors;
  const auto distance = [](double y) { return std::min(y, 2 - y); };  // from the nearer drained face, over H
  const double y1 = 0.5 * dx, y2 = 2 - 0.5 * dx, p0 = problem.initial_pressure(), Kv = problem.constrained();
  const double consolidation_settlement = (y2 - y1) * p0 / Kv;  // alpha = 1: the drained minus the undrained compression
  for (double T : times) {
    while (m.time < T - 0.5 * sim.time_step) sim.integrator->step(m, sim.time_step);
    double worst = 0;
    for (Index i : column)
      worst = std::max(worst, std::abs(pressure(m)[i] / p0 - problem.pressure(distance(m.reference_position[2 * i + 1]), m.time)));
    errors.pressure.push_back(worst);
    double exact = 0;
    const int intervals = 4000;
    for (int k = 0; k <= intervals; ++k) {
      const double y = y1 + (y2 - y1) * k / intervals;
      const double strain = (problem.load - p0 * problem.pressure(distance(y), m.time)) / Kv;
      exact += (k == 0 || k == intervals ? 0.5 : 1.0) * strain * (y2 - y1) / intervals;
    }
    const double measured = m.displacement[2 * column.front() + 1] - m.displacement[2 * column.back() + 1];
    errors.settlement.push_back(std::abs(measured - exact) / consolidation_settlement);
  }
  return errors;
}

}  // namespace

TEST_CASE("Terzaghi's consolidation: pressure isochrones and settlement against the series solution, converging") {
  const std::vector<double> times = {0.05, 0.2, 0.5, 1.0};
  for (bool reflect : {false, true}) {
    const TerzaghiErrors coarse = terzaghi_errors(10, times, reflect), fine = terzaghi_errors(20, times, reflect);
    for (std::size_t k = 0; k < times.size(); ++k) {
      INFO((reflect ? "reflected" : "held") << " drained layer, T_v = " << times[k] << ": pressure error / p0 "
                                            << coarse.pressure[k] << " (N = 10), " << fine.pressure[k]
                                            << " (N = 20); settlement error " << coarse.settlement[k] << ", "
                                            << fine.settlement[k]);
      WARN((reflect ? "reflected" : "held") << " drained layer, T_v = " << times[k] << ": pressure error / p0 "
                                            << coarse.pressure[k] << " (N = 10), " << fine.pressure[k]
                                            << " (N = 20); settlement error " << coarse.settlement[k] << ", "
                                            << fine.settlement[k]);
      CHECK(fine.pressure[k] < coarse.pressure[k]);
      CHECK(fine.settlement[k] < coarse.settlement[k]);
      // The bound, 2 % of p0, at the finer level (met with the reflected face only);
      // the same for the settlement, over the consolidation settlement.
      if (reflect) CHECK(fine.pressure[k] < 0.02);
      if (reflect) CHECK(fine.settlement[k] < 0.02);
    }
  }
}

namespace {
// The closed-body scene above with drained faces and a flux: sub-cycled flow, volume change,
// gravity, every condition on the fluid.
std::string restart_scene(const char* formulation) {
  return fluid_block_scene(
      2, {{"formulation", formulation}, {"jitter", "0.2"},
          {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\" biot_coefficient=\"0.9\" "
                    "initial_pressure=\"2e4 * sin(3 * x) * cos(2 * y)\" gravity=\"0 -9.81\""},
          {"extra", "<initial_velocity vx=\"0.5 * sin(5 * y)\" vy=\"0.4 * cos(4 * x) * x\"/>\n"
                    "<regions><region name=\"left\"><box lower=\"-1 -1\" upper=\"0.2 2\"/></region>"
                    "<region name=\"right\"><box lower=\"0.8 -1\" upper=\"2 2\"/></region></regions>\n"
                    "<boundary_conditions><boundary type=\"pore_pressure\" region=\"left\" pressure=\"1e4 * t * y\"/>"
                    "<boundary type=\"fluid_flux\" region=\"right\" flux=\"-1e-4\"/></boundary_conditions>\n"}});
}

std::vector<double> fluid_state(const Model& m) {
  std::vector<double> s = m.extra_fields.at("pore_pressure").values;
  s.insert(s.end(), m.displacement.begin(), m.displacement.end());
  s.insert(s.end(), m.velocity.begin(), m.velocity.end());
  return s;
}
}  // namespace

TEST_CASE("with the pore fluid, a restart continues bit for bit and one and two threads agree bitwise") {
  for (const char* formulation : {"", "bond_associated"}) {
    INFO("formulation " << (*formulation ? formulation : "point"));
    const TemporaryDirectory dir("periporo_pore_fluid_restart");
    const std::filesystem::path file = dir.path() / "checkpoint.h5";
    std::vector<double> straight, threads_one;
    {
      testing::Environment env;
      Scene scene = env.build(restart_scene(formulation));
      Simulation& sim = *scene.simulation;
      for (const auto& [dof, v] : sim.initial_velocity) sim.model.velocity[dof] = v;
      sim.integrator->initialize(sim.model);
      for (int n = 0; n < 30; ++n) sim.integrator->step(sim.model, sim.time_step);
      write_checkpoint(sim, scene.text, file);
      for (int n = 0; n < 30; ++n) sim.integrator->step(sim.model, sim.time_step);
      straight = fluid_state(sim.model);
    }
    {
      testing::Environment env;
      Scene scene = env.build(restart_scene(formulation));
      restore_checkpoint(*scene.simulation, file);
      for (int n = 0; n < 30; ++n) scene.simulation->integrator->step(scene.simulation->model, scene.simulation->time_step);
      CHECK(fluid_state(scene.simulation->model) == straight);  // exact equality
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      testing::Environment env;
      Scene scene = env.build(restart_scene(formulation));
      Simulation& sim = *scene.simulation;
      for (const auto& [dof, v] : sim.initial_velocity) sim.model.velocity[dof] = v;
      sim.integrator->initialize(sim.model);
      for (int n = 0; n < 60; ++n) sim.integrator->step(sim.model, sim.time_step);
      threads_one = fluid_state(sim.model);
    }
    CHECK(threads_one == straight);
  }
}

TEST_CASE("bad pore fluid input is refused with the element and the reason") {
  testing::Environment env;
  const auto refused = [&](const std::string& xml, const std::string& expected) {
    try {
      env.build(xml);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(expected) != std::string::npos);
      return;
    }
    FAIL("accepted: " << xml);
  };
  // A condition on the fluid in a scene without it.
  std::string dry = testing::block_scene(
      2, {}, "<boundary_conditions><boundary type=\"fluid_flux\" region=\"all\" flux=\"1e-3\"/></boundary_conditions>");
  refused(dry, "unknown boundary condition type 'fluid_flux'");  // the plugin is not loaded
  // The plugin loaded, but no <fields> in the scene.
  refused(testing::block_scene(2, {{"plugin", "elastic\"/><plugin name=\"pore_fluid"}},
                               "<boundary_conditions><boundary type=\"fluid_flux\" region=\"all\" flux=\"1e-3\"/>"
                               "</boundary_conditions>"),
          "needs <fields><field type=\"pore_fluid\"");
  refused(fluid_block_scene(2, {{"field", "permeability=\"1e-12\""}}), "porosity");  // biot_modulus = auto needs it
  refused(fluid_block_scene(2, {{"field", "permeability=\"1e-12\" biot_modulus=\"1e8\" porosity=\"0.3\""}}),
          "here it would do nothing");
  refused(fluid_block_scene(2, {{"field", "permeability=\"1e-12\" biot_modulus=\"1e8\" grain_bulk_modulus=\"3e9\""}}),
          "is not used when biot_modulus is given");
  refused(fluid_block_scene(2, {{"field", "permeability=\"1e-12\" biot_modulus=\"1e8\" permeability_law=\"kozeny_carman\""}}),
          "kozeny_carman needs the initial porosity");
  refused(fluid_block_scene(2, {{"formulation", "bond_associated\" weights=\"consistent"}, {"upper", "3 3"}, {"jitter", "0.3"}}),
          "does not work with <correspondence weights=\"consistent\">");
  refused(fluid_block_scene(2, {{"field", "permeability=\"1e-12\" biot_modulus=\"1e8\" initial_pressure=\"1e4 * q\""}}),
          "initial_pressure");
  // A reflected drained face that is not midway between two rows of points.
  refused(fluid_block_scene(2, {{"extra", "<regions><region name=\"top\"><box lower=\"-1 0.8\" upper=\"2 2\"/></region></regions>"
                                          "<boundary_conditions><boundary type=\"pore_pressure\" region=\"top\" pressure=\"0\" "
                                          "face_point=\"0 0.83\" face_normal=\"0 1\"/></boundary_conditions>"}}),
          "no lattice point of the body at its mirror image");
  refused(fluid_block_scene(2, {{"extra", "<boundary_conditions><boundary type=\"pore_pressure\" region=\"all\" pressure=\"0\" "
                                          "face_point=\"0 1\"/></boundary_conditions>"}}),
          "face_point and face_normal go together");
}

TEST_CASE("a hydrostatic head under gravity drives no flow anywhere, and a prescribed flux adds exactly its volume") {
  for (int D : {2, 3}) {
    INFO("dimension " << D);
    testing::Environment env;
    // Held solid (J = 1): the fluid content changes only by flow and sources.
    const std::string held = D == 2 ? "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>"
                                      "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"y\" value=\"0\"/>"
                                    : "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"x\" value=\"0\"/>"
                                      "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"y\" value=\"0\"/>"
                                      "<boundary type=\"prescribed_displacement\" region=\"all\" component=\"z\" value=\"0\"/>";
    const std::string up = D == 2 ? "y" : "z";
    Scene scene = env.build(fluid_block_scene(
        D, {{"jitter", "0.3"}, {"upper", D == 2 ? "1 1" : "0.6 0.6 0.6"},
            {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\" gravity=\"" + std::string(D == 2 ? "0 -9.81" : "0 0 -9.81") +
                          "\" fluid_density=\"1000\" initial_pressure=\"1000 * 9.81 * (3 - " + up + ")\""},
            {"extra", "<boundary_conditions>" + held + "</boundary_conditions>\n"}}));
    Model& m = scene.simulation->model;
    const double h = 1e-3;
    const std::vector<double> rate = inflow_rate(m, 5e7, h);
    double worst = 0;
    for (Size i = 0; i < m.point_count(); ++i) worst = std::max(worst, std::abs(rate[i]) * h * 5e7 / (1000 * 9.81 * 3));
    CHECK(worst < 1e-12);  // phi = p - rho_f g . x is uniform: no exchange, at the surface too

    // A flux of 1e-4 m/s through the layer of the first column (x < dx, thickness dx).
    Scene inflow = env.build(fluid_block_scene(
        D, {{"upper", D == 2 ? "1 1" : "0.6 0.6 0.6"}, {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\""},
            {"extra", "<regions><region name=\"inlet\"><box lower=\"-1 -1" + std::string(D == 3 ? " -1" : "") +
                          "\" upper=\"0.1 2" + std::string(D == 3 ? " 2" : "") + "\"/></region></regions>"
                          "<boundary_conditions>" + held + "<boundary type=\"fluid_flux\" region=\"inlet\" flux=\"1e-4\"/>"
                          "</boundary_conditions>\n"}}));
    Simulation& sim = *inflow.simulation;
    sim.integrator->initialize(sim.model);
    for (int n = 0; n < 20; ++n) sim.integrator->step(sim.model, sim.time_step);
    const double area = D == 2 ? 1.0 : 0.36;  // the inlet face (per unit thickness in 2D)
    // J = 1 up to round-off (1e-16, which alpha V ln J would add at 1e-10 of this volume).
    double added = 0;
    for (Size i = 0; i < sim.model.point_count(); ++i) added += sim.model.volume[i] * pressure(sim.model)[i] / 5e7;
    const double expected = 1e-4 * area * sim.model.time;
    INFO("added " << added << ", expected " << expected);
    CHECK(std::abs(added - expected) < 1e-12 * expected);
  }
}

TEST_CASE("a linear pore pressure in a body at rest gives the force density -alpha grad p inside") {
  for (const char* formulation : {"", "bond_associated"}) {
    INFO("formulation " << (*formulation ? formulation : "point"));
    testing::Environment env;
    Scene scene = env.build(fluid_block_scene(2, {{"formulation", formulation}, {"upper", "2 2"},
                                                  {"field", "permeability=\"0\" biot_modulus=\"1e8\" biot_coefficient=\"0.7\" "
                                                            "initial_pressure=\"4e4 + 3e4 * x - 2e4 * y\""}}));
    Model& m = scene.simulation->model;
    m.compute_internal_force(0.0);
    const double g[2] = {3e4, -2e4}, scale = 0.7 * std::hypot(g[0], g[1]);
    // The force reaches the neighbours' families: 2 horizons (point), 3 (bond-associated).
    const double margin = (*formulation ? 3 : 2) * m.horizon;
    double worst = 0;
    Size inside = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      if (!testing::is_interior(m, static_cast<Index>(i), margin, Vec3::Zero(), Vec3(2, 2, 0))) continue;
      ++inside;
      for (int d = 0; d < 2; ++d)
        worst = std::max(worst, std::abs(m.force_density[2 * i + static_cast<Size>(d)] + 0.7 * g[d]) / scale);
    }
    REQUIRE(inside > 0);
    CHECK(worst < 1e-10);
  }
}

TEST_CASE("a saturated geostatic start: the effective initial stress with a hydrostatic pore pressure is the "
          "total-stress start") {
  // Ground surface at y = 2, water table at the surface, K0 = 0.6. The total-stress start
  // (material_stress total, no field's pressure in the force) has sigma_v = -rho g d,
  // sigma_h = K0 (sigma_v + u) - u; the coupled one gives the material
  // sigma' = sigma + u 1 and the field p = u = rho_w g d (alpha = 1): the total stress
  // P' - J p F^-T at F = 1 must be the same, at every point, to round-off.
  const auto start = [](const std::string& material_stress, const std::string& pressure) {
    testing::Environment env;
    Scene scene = env.build(fluid_block_scene(
        2, {{"upper", "1 2"}, {"density", "1800"},
            {"field", "permeability=\"0\" biot_modulus=\"1e8\" initial_pressure=\"" + pressure + "\""},
            {"extra", "<initial_stress type=\"geostatic\" surface=\"2\" K0=\"0.6\" water_density=\"1000\" "
                      "material_stress=\"" + material_stress + "\"/>\n"}}));
    Model& m = scene.simulation->model;
    m.compute_internal_force(0.0);
    return m.piola_stress;
  };
  const std::vector<Mat3> total = start("total", "0"), coupled = start("effective", "1000 * 9.81 * (2 - y)");
  REQUIRE(total.size() == coupled.size());
  double worst = 0, largest = 0;
  for (Size i = 0; i < total.size(); ++i) {
    worst = std::max(worst, (total[i] - coupled[i]).norm());
    largest = std::max(largest, total[i].norm());
  }
  INFO("largest difference " << worst << " Pa of " << largest << " Pa");
  CHECK(largest > 3e4);  // about 1800 g 2 m at the bottom
  CHECK(worst < 1e-9 * largest);
  // And the effective stress is not the total one: the option does change the material's start.
  const std::vector<Mat3> effective_dry = start("effective", "0");
  double shift = 0;
  for (Size i = 0; i < total.size(); ++i) shift = std::max(shift, (effective_dry[i] - total[i]).norm());
  CHECK(shift > 1e4);
}

TEST_CASE("Kozeny-Carman permeability: a uniformly dilated block exchanges k(J)/k0 times as much, on points and "
          "bonds") {
  // n0 = 0.4. J = 1.2: n = 1 - 0.6/1.2 = 0.5, k/k0 = (0.5/0.4)^3 (0.6/0.5)^2 = 2.8125.
  // J = 0.5 compacts the body beyond its grains (n would be negative): k = 0, no flow.
  for (const char* formulation : {"", "bond_associated"}) {
    INFO("formulation " << (*formulation ? formulation : "point"));
    const auto exchange = [&](const char* law, double J, double* flow_step) {
      testing::Environment env;
      const std::string porosity = std::string(law) == "kozeny_carman" ? " porosity=\"0.4\"" : "";
      Scene scene = env.build(fluid_block_scene(
          2, {{"formulation", formulation}, {"jitter", "0.2"},
              {"field", "permeability=\"1e-12\" biot_modulus=\"1e8\" permeability_law=\"" + std::string(law) + "\"" +
                            porosity + " initial_pressure=\"3e4 * x * x - 1e4 * y\""}}));
      Model& m = scene.simulation->model;
      const Mat3 F = Vec3(std::sqrt(J), std::sqrt(J), 1).asDiagonal();  // plane strain: J = F11 F22
      for (Size i = 0; i < m.point_count(); ++i) m.deformation_gradient[i] = m.previous_deformation_gradient[i] = F;
      for (Size q = 0; q < m.bond_integration.size(); ++q)
        m.bond_integration.deformation_gradient[q] = m.bond_integration.previous_deformation_gradient[q] = F;
      const std::vector<double> rate = inflow_rate(m, 1e8, 1e-3);  // at rest: no volume change in the step
      *flow_step = m.fields.at(0)->stable_time_step(m);
      return rate;
    };
    double step_constant = 0, step_dilated = 0, step_compacted = 0;
    const std::vector<double> constant = exchange("constant", 1.2, &step_constant);
    const std::vector<double> dilated = exchange("kozeny_carman", 1.2, &step_dilated);
    const std::vector<double> compacted = exchange("kozeny_carman", 0.5, &step_compacted);
    const double factor = std::pow(0.5 / 0.4, 3) * std::pow(0.6 / 0.5, 2);
    double worst = 0, largest = 0, left = 0;
    for (Size i = 0; i < constant.size(); ++i) {
      worst = std::max(worst, std::abs(dilated[i] - factor * constant[i]));
      largest = std::max(largest, std::abs(constant[i]));
      left = std::max(left, std::abs(compacted[i]));
    }
    INFO("largest exchange " << largest << ", error " << worst << "; compacted " << left);
    CHECK(largest > 0);
    CHECK(worst < 1e-10 * factor * largest);  // h M rate resolves the rate to about 1e-12 of p here
    CHECK(step_dilated == Approx(step_constant / factor).epsilon(1e-12));
    CHECK(left == 0);
    CHECK(std::isinf(step_compacted));
  }
}

TEST_CASE("a step that fails leaves the pore pressure of its start") {
  testing::Environment env;
  Scene scene = env.build(fluid_block_scene(
      2, {{"damping", "damping=\"none\" max_speed=\"1e-12\""},
          {"field", "permeability=\"1e-9\" biot_modulus=\"5e7\" initial_pressure=\"2e4 * sin(3 * x) * cos(2 * y)\""}}));
  // At rest, the pressure gradient sets the body moving: after one step a speed exceeds
  // max_speed and the step is undone.
  Simulation& sim = *scene.simulation;
  sim.integrator->initialize(sim.model);
  const std::vector<double> before = pressure(sim.model);
  CHECK_THROWS_AS(sim.integrator->step(sim.model, sim.time_step), RunError);
  CHECK(pressure(sim.model) == before);
}

TEST_CASE("the saturated example 1 in its drained limit carries the load of the dry specimen") {
  // examples/shear_bands/shear_bands_saturated.xml at dx = 0.05 with c_v = 100 m^2/s
  // (drainage time H^2/c_v = 0.01 s through the platens, against 0.5 s of loading),
  // against the same scene without the fluid. C_s = 0.5 (no softening), so that the
  // comparison does not depend on where a band happens to form.
  const double dx = 0.05, layer = 2 * 3.015 * dx;
  SceneOptions options;
  options.overrides = {"discretization.spacing=" + exact_text(dx), "integrator.end_time=0.525",
                       "stabilization.coefficient=0.5",
                       "bodies/body[specimen]/box.lower=0 " + exact_text(-layer),
                       "bodies/body[specimen]/box.upper=1 " + exact_text(2 + layer),
                       "regions/region[left_side]/box.upper=" + exact_text(dx) + " 2",
                       "regions/region[right_side]/box.lower=" + exact_text(1 - dx) + " 0",
                       "parameters.permeability=1.75e-8"};
  const auto file = std::filesystem::path(PERIPORO_SOURCE_DIR) / "examples/shear_bands/shear_bands_saturated.xml";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string dry = text.str();
  // The dry scene: no plugin, no field, no conditions on it.
  const auto erase_lines = [](std::string s, const std::string& marker) {
    for (auto at = s.find(marker); at != std::string::npos; at = s.find(marker)) {
      const auto begin = s.rfind('\n', at), end = s.find('\n', at);
      s.erase(begin, end - begin);
    }
    return s;
  };
  dry = erase_lines(erase_lines(dry, "<fields>"), "type=\"pore_pressure\"");
  dry.replace(dry.find("<plugin name=\"pore_fluid\"/>"), std::string("<plugin name=\"pore_fluid\"/>").size(), "");
  dry.replace(dry.find(" pore_pressure effective_stress darcy_velocity"), std::string(" pore_pressure effective_stress darcy_velocity").size(), "");
  dry.replace(dry.find(" pore_pressure\""), std::string(" pore_pressure\"").size(), "\"");
  std::vector<std::string> dry_overrides(options.overrides.begin(), options.overrides.end() - 1);
  double load[2] = {0, 0};
  for (int wet = 0; wet < 2; ++wet) {
    testing::Environment env;
    SceneOptions o = options;
    if (!wet) o.overrides = dry_overrides;
    Scene scene = wet ? build_scene_from_file(file, env.registry, env.plugins, o)
                      : build_scene_from_text(dry, "dry.xml", env.registry, env.plugins, o);
    REQUIRE(scene.simulation->model.fields.size() == static_cast<Size>(wet));
    Simulation& sim = *scene.simulation;
    for (const auto& [dof, v] : sim.initial_velocity) sim.model.velocity[dof] = v;
    sim.integrator->initialize(sim.model);
    while (sim.model.time < sim.end_time - 0.5 * sim.time_step) sim.integrator->step(sim.model, sim.time_step);
    std::vector<Index> top;
    for (Size i = 0; i < sim.model.point_count(); ++i)
      if (sim.model.reference_position[2 * i + 1] > 2.0) top.push_back(static_cast<Index>(i));
    load[wet] = -sim.model.reaction_force(top).y();
  }
  INFO("platen load at u = 0.2 m: dry " << load[0] << " N/m, drained " << load[1] << " N/m");
  CHECK(load[0] > 3e5);
  CHECK(std::abs(load[1] / load[0] - 1) < 0.02);
}

TEST_CASE("the undrained material-point path: Skempton's B of an elastic sample, and no fluid leaves") {
  // Consolidated drained to 100 kPa (axial log strain -0.0088), then compressed axially to
  // -0.0098, about 0.1 % more, undrained. For a Hencky skeleton the Kirchhoff mean stress is
  // tau_m = K ln J - alpha J p and p = -alpha M ln(J/J_0), so the pore pressure follows the
  // total mean stress exactly as Delta p = B_J (-Delta tau_m), B_J = alpha M / (K + alpha^2 M J):
  // Skempton's B (J = 1) with the Kirchhoff factor J. (Skempton's A = 1/3 of an isotropic
  // elastic skeleton is in this: only the mean stress enters.)
  const double K = 3.8e6, M = 3.8e7, alpha = 0.8;
  const auto model = testing::make_material("elastic", "hencky_elastic", {{"bulk_modulus", "3.8e6"}, {"shear_modulus", "2.2e6"}});
  MaterialPoint point(*model);
  LoadingPath path;
  path.kind = LoadingPath::Kind::triaxial;
  path.confining_stress = 1e5;
  path.axial_strain = -0.0098;
  path.steps = 50;
  path.biot_coefficient = alpha;
  path.biot_modulus = M;
  double consolidated_mean = 0, consolidated_log_volume = 0;
  run_loading_path(point, path, [&](long step, const MaterialPoint& mp) {
    if (step == path.consolidation_steps) {
      consolidated_mean = mp.kirchhoff_stress().trace() / 3;
      consolidated_log_volume = std::log(mp.deformation_gradient().determinant());
    }
  });
  REQUIRE(point.undrained());
  const Mat3& F = point.deformation_gradient();
  const double J = F.determinant();
  const double mean = point.kirchhoff_stress().trace() / 3;  // total Kirchhoff mean
  const double B = alpha * M / (K + alpha * alpha * M * J);
  CHECK(point.pore_pressure() / -(mean - consolidated_mean) == Approx(B).epsilon(1e-9));
  // No fluid left the sample: zeta = alpha ln(J/J_0) + p/M = 0.
  CHECK(std::abs(alpha * (std::log(J) - consolidated_log_volume) + point.pore_pressure() / M) < 1e-15);
  // The lateral total (Kirchhoff) stress stayed at the confinement while the pore pressure rose.
  CHECK(point.kirchhoff_stress()(1, 1) == Approx(-1e5).epsilon(1e-9));
  CHECK(point.pore_pressure() > 100);
}

namespace {
std::vector<double> mandel_centre_pressure(int N, const std::vector<double>& times, bool mirror) {
  testing::Environment env;
  Scene scene = env.build(testing::mandel_scene(testing::Mandel(), N, mirror));
  std::vector<double> result = testing::mandel_centre_history(*scene.simulation, times);
  REQUIRE(result.size() == times.size());
  return result;
}
}  // namespace

TEST_CASE("Mandel's problem: the undrained centre pressure of plane strain, the drained width, and the history converging") {
  // Drained sides as drained_face conditions at x = +-a, the symmetry plane and the platen
  // as impervious faces (testing::mandel_scene). The 3 % is met from N = 80
  // (docs/verification.md, "Mandel"; pore_fluid_study mandel), too slow for ctest.
  const testing::Mandel problem;
  const std::vector<double> times = {0.01, 0.03, 0.06, 0.1, 0.2, 0.4, 0.8};
  const std::vector<double> coarse = mandel_centre_pressure(10, times, true), fine = mandel_centre_pressure(20, times, true);
  double worst_coarse = 0, worst_fine = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double exact = problem.centre_pressure(times[k]);
    worst_coarse = std::max(worst_coarse, std::abs(coarse[k] - exact) / problem.initial());
    worst_fine = std::max(worst_fine, std::abs(fine[k] - exact) / problem.initial());
    WARN("t = " << times[k] << " s: p(0)/p0 exact " << exact / problem.initial() << ", N = 10: "
                << coarse[k] / problem.initial() << ", N = 20: " << fine[k] / problem.initial());
  }
  INFO("largest error over p0: N = 10 " << worst_coarse << ", N = 20 " << worst_fine);
  CHECK(worst_fine < worst_coarse);
  // Before the drainage reaches the centre (t = 0.01 s: a diffusion length sqrt(c t) = 0.1 a)
  // the centre holds the undrained plane-strain value p0 = F B (1 + nu_u) / (3a), which the
  // series raises by 2.4 % by then: within 2 % of the series at N = 20.
  CHECK(std::abs(fine[0] / problem.centre_pressure(times[0]) - 1) < 0.02);
  // Late on, one mode is left: p ~ exp(-a_1^2 c t / a^2), so the decay from t = 0.4 to 0.8
  // measures the drained width, a_eff / a = sqrt(ln(exact ratio) / ln(PD ratio)). The faces
  // belong at x = +-a: within 1 % (N = 20). Holding the outermost columns instead puts them
  // a spacing inside (measured 0.951), which this check tells apart.
  const auto drained_width = [&](const std::vector<double>& p) {
    return std::sqrt(std::log(problem.centre_pressure(0.8) / problem.centre_pressure(0.4)) / std::log(p[6] / p[5]));
  };
  const std::vector<double> held = mandel_centre_pressure(20, times, false);
  INFO("a_eff / a at N = 20: mirror faces " << drained_width(fine) << ", held columns " << drained_width(held));
  CHECK(std::abs(drained_width(fine) - 1) < 0.01);
  CHECK(std::abs(drained_width(held) - 1) > 0.02);
}
