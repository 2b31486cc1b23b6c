// The paper's example 2 (examples/sainte_monique/sainte_monique.xml) in the
// configurations of docs/examples/sainte_monique.md: the two cohesions, two
// resolutions, the stabilisation choices, bond failure with contact, the paper's fixed
// time step. Each run writes its outputs (VTK, point tables, landslide measures) to
// OUT/NAME and prints one table row: points, steps, time step, wall time (stage and
// total), retrogression, run-out, collapses, horsts.
//
// usage: sainte_monique_study [--out DIR] [--threads N] NAME...   (no NAME: list them)
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "periporo/base/registry.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_builder.hpp"
#include "periporo/base/error.hpp"
#include "periporo/simulation/model.hpp"

using namespace periporo;
namespace fs = std::filesystem;

namespace {

struct Configuration {
  std::string name, summary;
  std::vector<std::string> overrides;
  double critical_stretch = 0;  // > 0: bond failure and short-range contact
};

const std::vector<Configuration>& configurations() {
  static const std::vector<Configuration> list = {
      {"case2", "c0 = 35 kPa, dx = 0.75 m (the scene as it is)", {}},
      {"case1", "c0 = 30 kPa, dx = 0.75 m", {"parameters.c0=30e3"}},
      {"case2_dx1.5", "c0 = 35 kPa, dx = 1.5 m", {"parameters.dx=1.5"}},
      {"case1_dx1.5", "c0 = 30 kPa, dx = 1.5 m", {"parameters.dx=1.5", "parameters.c0=30e3"}},
      {"case2_failure", "case 2 with bond failure (s_c = 0.05) and short-range contact", {}, 0.05},
      {"case2_failure_0.02", "case 2 with bond failure (s_c = 0.02) and short-range contact", {}, 0.02},
      {"shear_failure", "C_s = 0.1 shear modulus with bond failure (s_c = 0.05) and contact, 38 s",
       {"parameters.stabilization=0.1", "stabilization.modulus=shear"}, 0.05},
      {"stab_shear_0.1_38", "C_s = 0.1 shear modulus, 38 s", {"parameters.stabilization=0.1", "stabilization.modulus=shear"}},
      {"case2_paper_dt", "case 2 with the paper's dt = 1e-4 s, first 3.8 s", {"integrator.time_step=1e-4",
                                                                             "integrator.end_time=3.8"}},
      {"stab_elastic_0.5", "case 2, C_s = 0.5 elastic modulus, 11 s",
       {"stabilization.modulus=elastic", "integrator.end_time=11"}},
      {"stab_split_0.1", "case 2, C_s = 0.1 split modulus, 11 s",
       {"parameters.stabilization=0.1", "integrator.end_time=11"}},
      {"stab_shear_0.1", "case 2, C_s = 0.1 shear modulus, 11 s",
       {"parameters.stabilization=0.1", "stabilization.modulus=shear", "integrator.end_time=11"}},
      {"stab_shear_1", "case 2, C_s = 1 shear modulus, 11 s",
       {"parameters.stabilization=1", "stabilization.modulus=shear", "integrator.end_time=11"}},
      {"stab_shear_3", "case 2, C_s = 3 shear modulus, 11 s",
       {"parameters.stabilization=3", "stabilization.modulus=shear", "integrator.end_time=11"}},
      {"weak_25", "c0 = 25 kPa (the weakest admissible with K0 = 0.5), dx = 0.75 m", {"parameters.c0=25e3"}},
  };
  return list;
}

std::string scene_text(const Configuration& c) {
  std::ifstream in(fs::path(PERIPORO_SOURCE_DIR) / "examples/sainte_monique/sainte_monique.xml");
  std::stringstream s;
  s << in.rdbuf();
  std::string xml = s.str();
  if (c.critical_stretch > 0) {
    const auto stab = xml.find("  <materials>");
    xml.insert(stab, "  <bond_failure critical_stretch=\"" + std::to_string(c.critical_stretch) + "\"/>\n");
    const auto end = xml.find("  </boundary_conditions>");
    xml.insert(end, "    <boundary type=\"short_range_contact\" region=\"all\"/>\n");
  }
  return xml;
}

std::string summary_line(const fs::path& file, const std::string& start) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(start, 0) == 0) return line.substr(line.find(':') + 2);
  return "?";
}

std::string collapse_times(const fs::path& file) {
  std::ifstream in(file);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("  t = ", 0) == 0) out += (out.empty() ? "" : ", ") + line.substr(6, line.find(" s,") - 6);
  return out;
}

std::string horst_angles(const fs::path& file) {
  std::ifstream in(file);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("  x = ", 0) == 0) {
      const auto apex = line.find("apex ");
      out += (out.empty() ? "" : ", ") + line.substr(apex + 5, line.find(" deg", apex) - apex - 5);
    }
  return out.empty() ? "-" : out;
}

void run(const Configuration& c, const fs::path& out_root) {
  Registry registry = Registry::with_builtins();
  PluginLoader plugins({PERIPORO_TEST_PLUGIN_DIR});
  SceneOptions options;
  options.overrides = c.overrides;
  const auto start = std::chrono::steady_clock::now();
  Scene scene = build_scene_from_text(scene_text(c), "sainte_monique.xml", registry, plugins, options);
  Simulation& sim = *scene.simulation;
  const fs::path dir = out_root / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  double stage_seconds = 0;
  bool in_stage = true;
  std::string failure;
  try {
    sim.run(dir, [&](const Progress& p) {
      if (in_stage && p.stage.empty()) {
        stage_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        in_stage = false;
      }
    });
  } catch (const RunError& e) {
    failure = e.what();
    failure = " UNSTABLE at t = " + std::to_string(sim.model.time) + " s: " + failure.substr(0, failure.find('\n'));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const fs::path summary = dir / "landslide_summary.txt";
  std::printf("| %s%s | %.3g | %zu | %ld | %.3g | %.1f | %.1f | %s | %s | %s (%s) | %s |\n", c.name.c_str(),
              failure.c_str(),
              sim.model.spacing, sim.model.point_count(), sim.total_steps(), sim.time_step, stage_seconds, wall,
              summary_line(summary, "retrogression").c_str(), summary_line(summary, "run-out").c_str(),
              summary_line(summary, "collapses").c_str(), collapse_times(summary).c_str(), horst_angles(summary).c_str());
  if (c.critical_stretch > 0)
    std::printf("|   (%s: %zu of %zu bond directions broken, %zu points detached) |\n", c.name.c_str(),
                sim.model.broken_bonds, sim.model.bonds.bond_count(),
                static_cast<Size>(std::count(sim.model.detached.begin(), sim.model.detached.end(), 1)));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path out = "sainte_monique_study";
  int threads = 0;
  std::vector<std::string> names;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--out") && k + 1 < argc) out = argv[++k];
    else if (!std::strcmp(argv[k], "--threads") && k + 1 < argc) threads = std::atoi(argv[++k]);
    else names.emplace_back(argv[k]);
  }
  if (names.empty()) {
    for (const auto& c : configurations()) std::printf("%-18s %s\n", c.name.c_str(), c.summary.c_str());
    return 0;
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  std::printf("| run | dx (m) | points | steps | dt (s) | stage wall (s) | total wall (s) | retrogression (m) | "
              "run-out (m) | collapses (times, s) | horst apex angles (deg) |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : names) {
    bool found = false;
    for (const auto& c : configurations())
      if (c.name == name) {
        run(c, out);
        found = true;
      }
    if (!found) {
      std::fprintf(stderr, "unknown configuration '%s' (run without arguments for the list)\n", name.c_str());
      return 2;
    }
  }
  return 0;
}
