// The paper's example 2 (examples/sainte_monique/sainte_monique.xml, issue 5) at the
// sizes ctest can afford:
// - after the equilibration stage (dx = 0.75 m, the paper's resolution) the plateau's
//   interior (2 horizons from ground and base) is geostatic: total vertical stress within 2 % of rho g depth, effective
//   horizontal stress within 2 % of K0 times the effective vertical one (pore pressure
//   rho_w g depth), no yielded point, kinetic energy at rest (< 1e-6 of the stored);
// - the coarse slope (dx = 1 m, the shipped scene: bond-associated, base friction 0.3 on
//   the effective stress; docs/examples/sainte_monique.md) after the retaining support is removed: the failure
//   starts at the toe (at 0.5 s every point displaced by more than 1 m since t = 0 lies
//   in front of the crest), the crest retreats (the slide reaches more than two slope
//   heights, 34 m, behind it), the front advances by more than 5 m, and nothing goes
//   unstable over 6 s;
// - the coarsest slope with bond failure (s_c = 0.02) and contact on the shipped volume
//   runs to 5 s (it went unstable at 3.02 s before a pair's volume from its ends was
//   weighed by their families' intact share);
// - the coarsest slope (dx = 1.5 m) on a weak base (mu = 0.04, a weak layer at the toe
//   level): the slide starts at the toe and retrogresses beyond two slope heights
//   (34 m) within 8 s, stably;
// - the spread (issue 15): the saturated variant at dx = 1.5 m with the weakening base
//   and a brittle clay retrogresses in at least two stages, beyond two slope heights,
//   stably. The kinetic energy of the whole slide has one peak in every run
//   (docs/examples/sainte_monique.md), so the stages are counted on the scarp.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "modules/landslide/landslide_measures.hpp"
#include "periporo/base/temporary_directory.hpp"
#include "periporo/constitutive/material_point.hpp"
#include "landslide_summary.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {

const std::filesystem::path examples = std::filesystem::path(PERIPORO_SOURCE_DIR) / "examples/sainte_monique";
const std::filesystem::path scene_file = examples / "sainte_monique.xml";
const std::filesystem::path scene_file_3d = examples / "sainte_monique_3d.xml";

Scene build(const std::vector<std::string>& overrides, const std::filesystem::path& file = scene_file) {
  testing::Environment env;
  SceneOptions options;
  options.overrides = overrides;
  // No outputs: the tests read the model.
  options.overrides.push_back("outputs/output[vtk].at=38");
  return build_scene_from_file(file, env.registry, env.plugins, options);
}

// A coarse slope run: the retrogression at 0.5 s, the largest one after it and the run-out
// at the end, all counted from the state at t = 0 (after the stage).
struct SlideHistory {
  SlopeReference ref;
  double early = std::nan(""), later = -1e9, front = 0, end_time = 0;
  Size broken = 0;  // bond directions broken by the end (with <bond_failure>)
};

SlideHistory run_slide(const std::vector<std::string>& overrides, const char* scratch_name,
                       const std::filesystem::path& file = scene_file) {
  Scene scene = build(overrides, file);
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  SlideHistory h;
  h.ref = slope_reference(m);
  const TemporaryDirectory scratch(scratch_name);
  std::vector<double> start;
  sim.run(scratch.path(), [&](const Progress& p) {
    if (!p.stage.empty()) return;
    if (start.empty()) start = m.displacement;  // the state at t = 0 (after the first step: < 1 mm)
    if (std::isnan(h.early) && p.time >= 0.5) h.early = retrogression(m, h.ref, 1.0, start);
    if (p.time >= 0.5) h.later = std::max(h.later, retrogression(m, h.ref, 1.0, start));
    h.front = run_out(m, h.ref);
  });
  h.end_time = m.time;
  h.broken = m.broken_bonds;
  return h;
}

}  // namespace

TEST_CASE("Sainte-Monique: the slope after equilibration is geostatic and at rest") {
  Scene scene = build({"integrator.end_time=1e-9"});  // one main step: the stage is what counts
  Simulation& sim = *scene.simulation;
  const TemporaryDirectory scratch("periporo_slope_equilibrium");
  sim.run(scratch.path());
  const Model& m = sim.model;
  REQUIRE(sim.stage_reports.size() == 1);
  const double rho = 1480, rho_w = 1000, g = 9.81, K0 = 0.5;
  const double top = std::ceil(17 / m.spacing - 0.5) * m.spacing;
  double worst_v = 0, worst_h = 0;
  Size checked = 0;
  for (Size i = 0; i < m.point_count(); ++i) {
    const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1];
    const double depth = top - y;
    // The interior: 2 horizons from the ground and from the base (the support there acts
    // on the bottom row only; docs/theory.md 6.1: a nonlocal skin needs 2 delta).
    if (x < 50 || x > 250 || depth < 2 * m.horizon || y < 2 * m.horizon) continue;
    const Mat3 F = m.deformation_gradient[i];
    const Mat3 sigma = m.piola_stress[i] * F.transpose() / F.determinant();
    const double sv = -rho * g * depth, u = rho_w * g * depth;
    worst_v = std::max(worst_v, std::abs(sigma(1, 1) - sv) / std::abs(sv));
    worst_h = std::max(worst_h, std::abs((sigma(0, 0) + u) - K0 * (sv + u)) / std::abs(K0 * (sv + u)));
    ++checked;
  }
  std::vector<double> yielded(m.point_count(), 0.0);
  m.material_output(0, 4, yielded);
  double any_yielded = 0;
  for (double f : yielded) any_yielded += f;
  const double kinetic = sim.stage_reports.front().kinetic_energy;
  INFO(checked << " interior points; worst sigma_v error " << worst_v << ", worst sigma_h' error " << worst_h
               << "; yielded " << any_yielded << "; kinetic " << kinetic << " J/m, stored " << m.stored_energy()
               << "; out of balance " << sim.stage_reports.front().out_of_balance);
  CHECK(checked > 1000);
  CHECK(worst_v < 0.02);
  CHECK(worst_h < 0.02);
  CHECK(any_yielded == 0);
  CHECK(kinetic < 1e-6 * m.stored_energy());
}

TEST_CASE("Sainte-Monique, coarse: failure starts at the toe and retreats behind the crest, stably") {
  const SlideHistory h = run_slide({"parameters.dx=1.0", "integrator.end_time=6"}, "periporo_slope_coarse");
  INFO("retrogression at 0.5 s " << h.early << " m, largest later " << h.later << " m; run-out at 6 s " << h.front
                                 << " m");
  CHECK(h.early < 0);         // the moving mass starts in front of the crest: at the toe
  CHECK(h.later > 2 * 17.0);  // and reaches beyond two slope heights behind the crest (64.5 m;
                              // 39.5 m with a constant base friction)
  CHECK(h.front > 5);         // 16.5 m (9.75 m)
  CHECK(h.end_time == Approx(6));  // no instability stopped the run
}

TEST_CASE("Sainte-Monique, coarse, weak base: the slide retrogresses beyond two slope heights, stably") {
  const SlideHistory h =
      run_slide({"parameters.dx=1.5", "parameters.mu=0.04", "integrator.end_time=8"}, "periporo_slope_weak_base");
  INFO("retrogression at 0.5 s " << h.early << " m, largest later " << h.later << " m; run-out at 8 s " << h.front
                                 << " m");
  CHECK(!(h.early > 0));  // at 0.5 s nothing behind the crest has moved 1 m yet (NaN: nothing has)
  CHECK(h.later > 2 * 17.0);
  CHECK(h.front > 5);
  CHECK(h.end_time == Approx(8));
}

TEST_CASE("Sainte-Monique, coarse, weakening base: the slide outruns the force balance of a base at peak strength") {
  // The base loses its friction with slip, from the shipped 0.097 to 0.04 (c_r under the
  // plateau) after 0.3 m. Once the soil behind the toe fails actively, its thrust
  // P_a = gamma (H - 2 c0 / gamma)^2 / 2 can push a base of strength tau only over
  // L = P_a / tau (docs/examples/sainte_monique.md): at the base's peak friction that is
  // 42.5 m at dx = 1.5 (H = 16.5 m), which the non-weakening scene does not exceed
  // (36.8 m after 38 s). A weakened base must let the slide run well past it.
  const SlideHistory h = run_slide({"parameters.dx=1.5", "parameters.mu_residual=0.04", "parameters.weakening_slip=0.3",
                                    "integrator.end_time=8"},
                                   "periporo_slope_weakening_base");
  const double gamma = 1480 * 9.81, H = 16.5, c0 = 35e3, mu_peak = 0.3 * (1480 - 1000) / 1480.0;
  const double thrust = 0.5 * gamma * (H - 2 * c0 / gamma) * (H - 2 * c0 / gamma);
  const double peak_bound = thrust / (mu_peak * gamma * H);
  INFO("retrogression at 0.5 s " << h.early << " m, largest later " << h.later << " m (peak-strength bound "
                                 << peak_bound << " m); run-out at 8 s " << h.front << " m");
  CHECK(!(h.early > 0));                 // it starts at the toe
  CHECK(h.later > 1.5 * peak_bound);     // measured 86 m
  CHECK(h.front > 10);                   // measured 18.1 m
  CHECK(h.end_time == Approx(8));        // no instability stopped the run
}

TEST_CASE("Sainte-Monique in 3D, coarse: the slab between smooth side walls slides as its plane-strain section") {
  // examples/sainte_monique/sainte_monique_3d.xml: the section extruded 18 m along y
  // between smooth walls, each a plane of symmetry, so the slab must fail as the 2D
  // section does (the 2D scene on the 3D scene's point formulation and time step).
  // Both at dx = 3 m with the same shortened stage (3 s), 6 s after the release; the 2D
  // and 3D lattices, families, stress updates and walls are separate computations. The
  // retrogression is quantised by the lattice (a column's X): equal within one spacing.
  // The run-out may differ by the walls' nonlocal skin (their families are cut across
  // y): 5 % (measured 1.0 %; 0.2 % at dx = 1.5 m over 38 s: docs/examples/sainte_monique_3d.md).
  const std::vector<std::string> common = {"parameters.dx=3", "parameters.equilibration=3",
                                           "stages/stage[equilibration].equilibrium_tolerance=1",
                                           "integrator.end_time=6"};
  std::vector<std::string> slab = common, section = common;
  slab.push_back("parameters.width=18");
  section.push_back("parameters.safety=0.8");
  const SlideHistory h3 = run_slide(slab, "periporo_slope_3d", scene_file_3d);
  // The 2D scene on the point formulation: its <correspondence> swapped for the 3D
  // scene's split penalty, through a copy of the file.
  const TemporaryDirectory scratch("periporo_slope_2d_point");
  std::string xml;
  {
    std::ifstream in(scene_file);
    xml.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string bond = "<correspondence type=\"bond_associated\" volume=\"yielding\"/>";
  REQUIRE(xml.find(bond) != std::string::npos);
  xml.replace(xml.find(bond), bond.size(), "<stabilization coefficient=\"0.5\" modulus=\"split\"/>");
  const std::filesystem::path point_file = scratch.path() / "sainte_monique_point.xml";
  std::ofstream(point_file) << xml;
  const SlideHistory h2 = run_slide(section, "periporo_slope_2d", point_file);
  INFO("3D: retrogression " << h3.later << " m, run-out " << h3.front << " m; 2D: " << h2.later << " m, " << h2.front
                            << " m");
  CHECK(h3.end_time == Approx(6));
  CHECK(h2.later > 2 * 17.0);  // the section does fail (97.5 m)
  CHECK(std::abs(h3.later - h2.later) <= 3.0 + 1e-9);
  CHECK(std::abs(h3.front - h2.front) <= 0.05 * h2.front);
}

TEST_CASE("Sainte-Monique, coarse, bond failure and contact on the shipped volume: the slide runs on where a "
          "damaged family's volume made it go unstable") {
  // The shipped dry scene (volume="yielding") with bond failure at s_c = 0.02 and
  // short-range contact, dx = 1.5 m. Before a pair took its ends' volume only as far as
  // their families are intact (docs/theory.md 3.3a), this run stopped at t = 3.02 s with
  // 6606 bond directions broken: a vertical bond at the base collapsed under the
  // overburden. To 5 s the slide must run on, stably, with bonds really breaking, and
  // reach two slope heights behind the crest.
  std::string xml;
  {
    std::ifstream in(scene_file);
    xml.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string materials = "  <materials>", contact_end = "  </boundary_conditions>";
  REQUIRE(xml.find(materials) != std::string::npos);
  xml.insert(xml.find(materials), "  <bond_failure critical_stretch=\"0.02\"/>\n");
  xml.insert(xml.find(contact_end), "    <boundary type=\"short_range_contact\" region=\"all\"/>\n");
  const TemporaryDirectory scratch("periporo_slope_failure_scene");
  const std::filesystem::path file = scratch.path() / "sainte_monique_failure.xml";
  std::ofstream(file) << xml;
  const SlideHistory h = run_slide({"parameters.dx=1.5", "integrator.end_time=5"}, "periporo_slope_failure", file);
  INFO("retrogression " << h.later << " m, run-out " << h.front << " m, " << h.broken
                        << " bond directions broken, up to t = " << h.end_time << " s");
  CHECK(h.end_time == Approx(5));  // no instability stopped the run
  CHECK(h.broken > 1000);          // the bonds do break
  CHECK(h.later > 2 * 17.0);
}

TEST_CASE("Sainte-Monique saturated: the equilibrated start is geostatic with a hydrostatic pore pressure, and the "
          "coarse slide runs stably") {
  // examples/sainte_monique/sainte_monique_saturated.xml. After the stage at dx = 0.75 m,
  // beyond three horizons from the ground and the base (the bond formulation's surface
  // layer; within it the fluid, which sees the share-averaged volume change of the bonds,
  // leaves the total stress up to 12 % from the dry scene's and the pressure oscillating
  // row to row by up to 18 %: docs/examples/sainte_monique.md): sigma_v meets the dry
  // test's 2 % (measured 0.6 %); sigma_h' misses it (3.5 %: 1 % of sigma_v is 6 % of
  // K0 sigma_v'), so its bound here is 5 %, a guard against the row-to-row mode spreading
  // inwards, not a claim of accuracy; the pressure within 5 % of rho_w g depth (2.1 %).
  const auto saturated = examples / "sainte_monique_saturated.xml";
  {
    Scene scene = build({"integrator.end_time=1e-9"}, saturated);
    const TemporaryDirectory scratch("periporo_slope_saturated_stage");
    scene.simulation->run(scratch.path());
    const Model& m = scene.simulation->model;
    const auto& p = m.extra_fields.at("pore_pressure").values;
    const double rho = 1480, rho_w = 1000, g = 9.81, K0 = 0.5;
    const double top = std::ceil(17 / m.spacing - 0.5) * m.spacing;
    double worst_v = 0, worst_h = 0, worst_p = 0;
    Size checked = 0;
    for (Size i = 0; i < m.point_count(); ++i) {
      const double x = m.reference_position[2 * i], y = m.reference_position[2 * i + 1];
      const double depth = top - y;
      if (x < 50 || x > 250 || depth < 3 * m.horizon || y < 3 * m.horizon) continue;
      const Mat3& F = m.deformation_gradient[i];
      const Mat3 sigma = m.piola_stress[i] * F.transpose() / F.determinant();  // total
      const double sv = -rho * g * depth, u = rho_w * g * depth;
      worst_v = std::max(worst_v, std::abs(sigma(1, 1) - sv) / std::abs(sv));
      worst_h = std::max(worst_h, std::abs((sigma(0, 0) + u) - K0 * (sv + u)) / std::abs(K0 * (sv + u)));
      worst_p = std::max(worst_p, std::abs(p[i] - u) / u);
      ++checked;
    }
    INFO(checked << " points; worst sigma_v error " << worst_v << ", sigma_h' " << worst_h << ", pore pressure " << worst_p);
    CHECK(checked > 1000);
    CHECK(worst_v < 0.02);
    CHECK(worst_h < 0.05);
    CHECK(worst_p < 0.05);
  }
  // The slide at dx = 1.5 m, 12 s, on the paper's constant base friction (on the scene's
  // weakening base the slide is still running at 12 s): the point-gradient coupling of the
  // fluid on bonds went unstable at 11.4 s here (a bond inverted; docs/theory.md 9.1).
  Scene scene = build({"parameters.dx=1.5", "parameters.mu_residual=mu", "integrator.end_time=12"}, saturated);
  Simulation& sim = *scene.simulation;
  const Model& m = sim.model;
  double peak_kinetic = 0, last_kinetic = 0;
  const TemporaryDirectory scratch("periporo_slope_saturated");
  sim.run(scratch.path(), [&](const Progress& progress) {
    if (!progress.stage.empty()) return;
    double kinetic = 0;
    for (Size i = 0; i < m.point_count(); ++i)
      kinetic += 0.5 * m.density[i] * m.volume[i] * (std::pow(m.velocity[2 * i], 2) + std::pow(m.velocity[2 * i + 1], 2));
    peak_kinetic = std::max(peak_kinetic, kinetic);
    last_kinetic = kinetic;
  });
  INFO("kinetic energy peak " << peak_kinetic << ", at the end " << last_kinetic << " J/m");
  CHECK(m.time == Approx(12));               // no instability stopped the run
  CHECK(peak_kinetic > 1e4);                 // the slope did fail (the collapse near 2 s)
  CHECK(last_kinetic < 0.2 * peak_kinetic);  // and it is coming to rest, not running away
}

TEST_CASE("Sainte-Monique saturated, coarse, brittle: the spread retrogresses in stages beyond two slope heights, "
          "stably") {
  // The saturated variant (no volumetric locking of the bonds: the fluid carries the
  // undrained bulk modulus on each point's averaged volume change) with its weakening
  // base and the clay softening to c_r over 3 m of slip, dx = 1.5 m,
  // 18 s (the study's saturated_slip3_dx1.5: stages from 0.9 s to 51.75 m, from 14.2 s to
  // 78.75 m, then two more by 38 s; docs/examples/sainte_monique.md, sixth round). The
  // stages, as the landslide output counts them by default: the scarp's retreats between
  // standstills of 2 s (the time a block of the slope's height takes to fall through it,
  // sqrt(2 H / g) = 1.9 s), each of at least a horizon (landslide_measures.hpp).
  // The scene's brittle variant, one override away (its comment).
  Scene scene = build({"parameters.dx=1.5", "parameters.h_slip=(cr - c0) / 3", "integrator.end_time=18"},
                      examples / "sainte_monique_saturated.xml");
  const TemporaryDirectory scratch("periporo_slope_spread");
  scene.simulation->run(scratch.path());
  // The scene's own landslide output.
  const auto stages = testing::stages_in_summary(scratch.path() / "landslide_summary.txt");
  std::ostringstream listed;
  for (const auto& st : stages) listed << " [" << st.start << "-" << st.end << " s: " << st.from << " -> " << st.to << " m]";
  const Model& m = scene.simulation->model;
  INFO(stages.size() << " stages:" << listed.str());
  CHECK(m.time == Approx(18));  // no instability stopped the run
  REQUIRE(stages.size() >= 2);
  CHECK(stages.front().from < 0);             // the first block fails in front of the crest: at the toe
  CHECK(stages.back().to > 2 * 17.0);         // beyond two slope heights (measured 77.25 m)
}

TEST_CASE("Sainte-Monique scenes: the clay softens by the paper's h per unit strain at every dx, and to c_r over "
          "3 m of slip with h_slip set") {
  // The scenes give the softening per unit slip across a band (h_slip, band; their
  // comment). A point of each scene's clay in pure shear, log strains (e, -e, 0) as in the
  // plugin's own test: J = 1, tau = (tau_xx - tau_yy) / 2 on the 45 deg planes, the
  // plastic engineering shear strain gamma^p = 2 (e - tau / 2G) and, on the Tresca cone,
  // zeta = gamma^p / sqrt 3 (docs/theory.md 4.3). The paper's law is c = c0 + h zeta
  // with h = -1 kPa whatever the resolution; the brittle variant's is
  // c = max(c_r, c0 + (c_r - c0) / 3 m x slip), the slip across a band one horizon wide
  // (delta = horizon x gamma^p). Both are written here from those definitions.
  const double c0 = 35e3, cr = 10e3, h = -1e3;
  struct Case {
    std::filesystem::path file;
    std::vector<std::string> overrides;
    bool brittle;
  };
  const auto saturated = examples / "sainte_monique_saturated.xml";
  for (const Case& k : {Case{scene_file, {}, false}, Case{scene_file, {"parameters.dx=1.5"}, false},
                        Case{saturated, {"parameters.dx=1.5"}, false},
                        Case{saturated, {"parameters.dx=1.5", "parameters.h_slip=(cr - c0) / 3"}, true},
                        Case{scene_file, {"parameters.dx=3", "parameters.h_slip=(cr - c0) / 3"}, true}}) {
    Scene scene = build(k.overrides, k.file);
    const Model& m = scene.simulation->model;
    const MaterialBinding& clay = m.materials.at(0);
    const double G = clay.moduli.shear;
    MaterialPoint mp(*clay.model);
    double worst = 0, softened = 0;
    for (int n = 1; n <= 2000; ++n) {
      const double e = 0.4 * n / 2000;
      mp.mixed_step({false, false, false}, Vec3(e, -e, 0));
      const Mat3 t = mp.kirchhoff_stress();
      const double tau = 0.5 * (t(0, 0) - t(1, 1));
      const double gamma_p = std::max(0.0, 2 * (e - tau / (2 * G)));
      const double c = k.brittle ? std::max(cr, c0 + (cr - c0) / 3 * m.horizon * gamma_p)
                                 : c0 + h * gamma_p / std::sqrt(3.0);
      const double expected = gamma_p < 1e-12 ? std::min(2 * G * e, c0) : c;
      worst = std::max(worst, std::abs(tau - expected) / c0);
      softened = c0 - tau;
    }
    INFO(k.file.filename().string() << " dx " << m.spacing << (k.brittle ? " brittle" : "") << ": worst error "
                                    << worst << " c0, softened by " << softened << " Pa at e = 0.4");
    CHECK(worst < 1e-8);
    // The paper's softening is small but seen (402 Pa at this strain: gamma^p = 0.697);
    // the brittle clay reaches c_r.
    CHECK(softened > (k.brittle ? c0 - cr - 1 : 300.0));
  }
}
