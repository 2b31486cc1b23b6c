// `periporo run` and `periporo check`.
#include <tbb/global_control.h>

#include <csignal>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "apps/periporo/commands.hpp"
#include "apps/periporo/output_folder.hpp"
#include "apps/periporo/progress_line.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/base/version.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/mechanics/stable_time_step.hpp"
#include "periporo/plugin/plugin_loader.hpp"
#include "periporo/scene/scene_builder.hpp"

namespace periporo::app {

namespace fs = std::filesystem;

namespace {

// On several ranks every rank meets the same input error (the set-up is the same on
// all); rank 0 alone reports it, and alone writes what the run says.
bool reporter() { return Communicator::world().rank() == 0; }

int input_error(const std::string& message) {
  if (reporter()) std::cerr << "periporo: error: " << message << "\n";
  return 2;
}

// The bonds of the owned points of every rank (collective).
Size global_bond_count(const Model& m) {
  long long bonds = 0;
  for (Size i = m.decomposition.owned_begin; i < m.decomposition.owned_end; ++i)
    bonds += static_cast<long long>(m.bonds.offset[i + 1] - m.bonds.offset[i]);
  return static_cast<Size>(Communicator::world().sum(bonds));
}

Scene build(const RunOptions& options, Registry& registry, PluginLoader& plugins) {
  SceneOptions scene_options;
  scene_options.overrides = options.overrides;
  scene_options.no_plugin_path = options.no_plugin_path;
  return build_scene_from_file(options.scene, registry, plugins, scene_options);
}

std::string describe(const Scene& scene) {
  const Model& m = scene.simulation->model;
  const Simulation& s = *scene.simulation;
  std::string text;
  const Size points = m.decomposition.global_count, bonds = global_bond_count(m);
  char line[512];
  std::snprintf(line, sizeof line,
                "scene      %s%s%s\npoints     %zu (%dD), bonds %zu (%.1f per point)\n"
                "spacing    %g m, horizon %g m\ntime step  %g s [%s], %ld steps to %g s\n",
                scene.source.c_str(), scene.title.empty() ? "" : ": ", scene.title.c_str(),
                points, m.dimension, bonds, points ? double(bonds) / double(points) : 0.0,
                m.spacing, m.horizon, s.time_step, s.time_step_origin.c_str(), s.total_steps(),
                s.end_time);
  text += line;
  if (m.decomposition.distributed())
    text += "ranks      " + std::to_string(m.decomposition.ranks) + " (ghost layers " +
            std::to_string(static_cast<int>(ghost_depth_cutoffs(m.on_bonds()))) + " bond cutoffs deep)\n";
  // A fixed step above the estimate: allowed (the estimate is conservative), but the
  // measured limit is only 2.0-2.3 times it (docs/verification.md).
  const double estimate = stable_time_step(m);
  if (s.time_step > estimate) {
    std::snprintf(line, sizeof line,
                  "warning    the time step is %.3g x the stable estimate %g s; runs go unstable from about 2 x "
                  "(measured 2.0-2.3 x, docs/verification.md)\n",
                  s.time_step / estimate, estimate);
    text += line;
  }
  if (!m.bond_integration.weight_report.empty()) text += "weights    " + m.bond_integration.weight_report + "\n";
  for (const auto& field : m.fields)
    if (const std::string d = field->describe(m, s.time_step); !d.empty()) text += "field      " + d + "\n";
  for (const auto& w : scene.warnings) text += "warning    " + w + "\n";
  for (const auto& stage : s.stages) {
    std::snprintf(line, sizeof line, "stage      %s: %g s before t = 0, time step %g s [%s]%s\n", stage.name.c_str(),
                  stage.duration, stage.time_step, stage.time_step_origin.c_str(),
                  stage.re_reference ? ", then re-referenced" : "");
    text += line;
  }
  for (const auto& e : s.events) {
    if (e.remove_region.empty())
      std::snprintf(line, sizeof line, "event      t = %g s: remove boundary conditions '%s'\n", e.time,
                    e.remove_boundary.c_str());
    else
      std::snprintf(line, sizeof line, "event      t = %g s: remove the %zu points of region '%s'\n", e.time,
                    static_cast<std::size_t>(s.model.region_size(e.points)), e.remove_region.c_str());
    text += line;
  }
  return text;
}

// The names (in the output folder) that this run writes.
std::vector<std::string> files_of(const Simulation& sim) {
  std::vector<std::string> files = {"run_info.txt", "scene.xml", "stages.csv", sim.checkpoint.file};
  for (const auto& o : sim.outputs)
    for (const auto& f : o.output->files()) files.push_back(f);
  return files;
}

// A restart continues the files of its own run: the folder must hold that run's scene.
std::string not_the_runs_folder(const fs::path& dir, const std::string& scene_text) {
  std::ifstream in(dir / "scene.xml", std::ios::binary);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!fs::exists(dir / "run_info.txt") || saved != scene_text)
    return "output folder " + dir.string() + " is not the folder of the checkpoint's run (its run_info.txt and "
           "scene.xml are missing or differ): restart into the run's own folder";
  return {};
}

}  // namespace

int check_command(const RunOptions& options) {
  try {
    Registry registry = Registry::with_builtins();
    PluginLoader plugins;
    const Scene scene = build(options, registry, plugins);
    const std::string text = describe(scene);
    if (reporter()) std::cout << text << "ok: the scene is valid\n";
    return 0;
  } catch (const InputError& e) {
    return input_error(e.what());
  }
}

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int signal) { stop_signal = signal; }

// Checks a checkpoint against the scene and the program; restores it into the simulation.
bool restore(const RunOptions& options, Scene& scene, std::string& problem) {
  const CheckpointInfo info = read_checkpoint_info(options.restart);
  if (info.version != version()) {
    problem = options.restart + " was written by periporo " + info.version + "; this is periporo " +
              version() + ": restart with the same version";
    return false;
  }
  if (info.scene != scene.text) {
    std::istringstream a(info.scene), b(scene.text);
    std::string la, lb;
    int line = 0;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    problem = options.restart + " belongs to a different scene (after --set overrides): line " +
              std::to_string(line + 1) + " of the scene as run was\n  " + la + "\nand is now\n  " + lb +
              "\n(a restart continues the same run: the scene, end_time included, cannot change; to run longer, "
              "start a new run)";
    return false;
  }
  problem = checkpoint_outside_run(info, *scene.simulation);
  if (!problem.empty()) {
    problem = options.restart + ": " + problem;
    return false;
  }
  restore_checkpoint(*scene.simulation, options.restart);
  return true;
}

int run_command(const RunOptions& options) {
  Registry registry = Registry::with_builtins();
  PluginLoader plugins;
  Scene scene;
  const bool restarting = !options.restart.empty();
  const Communicator& comm = Communicator::world();
  fs::path dir = options.output_directory.empty()
                     ? fs::path(fs::path(options.scene).stem().string() + "_results")
                     : fs::path(options.output_directory);
  try {
    scene = build(options, registry, plugins);
    std::string problem;
    if (restarting) {
      if (options.output_directory.empty()) dir = fs::path(options.restart).parent_path();
      if (dir.empty()) dir = ".";
      if (!restore(options, scene, problem)) return input_error(problem);
    }
  } catch (const InputError& e) {
    return input_error(e.what());
  } catch (const RunError& e) {  // an unreadable checkpoint
    return input_error(e.what());
  }
  std::string problem;
  FolderLock lock;
  if (restarting) {
    // Rank 0 checks and locks the folder; the others wait for its verdict.
    bool ready = true;
    if (reporter()) {
      problem = not_the_runs_folder(dir, scene.text);
      ready = problem.empty() && lock.acquire(dir, problem);
    }
    if (comm.any(!ready)) return input_error(problem);
  } else {
    // Rank 0 prepares the folder; the others wait for its verdict.
    const std::vector<std::string> files = files_of(*scene.simulation);
    bool ready = true;
    if (reporter()) {
      ready = prepare_output_directory(dir, options.overwrite, files, lock, problem);
      if (ready) write_manifest(dir, files);
    }
    if (comm.any(!ready)) return input_error(problem);
  }

  std::unique_ptr<tbb::global_control> threads;
  if (options.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(options.threads));
  const int used_threads = static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  if (options.threads > used_threads && !options.quiet)  // TBB caps the request; say so
    std::cerr << "periporo: note: --threads " << options.threads << " asked, " << used_threads
              << " available (TBB's limit on this machine)\n";
  const std::string summary = describe(scene);
  if (!reporter()) {
  } else if (!restarting) {
    std::ofstream(dir / "scene.xml") << scene.text;
    std::ofstream info(dir / "run_info.txt");
    info << "periporo " << version() << "\n" << summary << "threads    " << used_threads << "\n";
  } else {
    std::ofstream(dir / "run_info.txt", std::ios::app)
        << "restarted  from " << options.restart << " at step " << scene.simulation->model.step << "\n";
  }
  if (!options.quiet && reporter()) std::cout << summary << "threads    " << used_threads << "\noutput     " << dir.string() << "\n";

  Simulation& sim = *scene.simulation;
  ProgressLine progress(!options.quiet && reporter() && isatty(STDERR_FILENO));
  const auto start = std::chrono::steady_clock::now();
  RunControl control;
  control.scene_text = scene.text;
  control.stop_signal = &stop_signal;
  control.resume = restarting;
  // A closed terminal (SIGHUP) stops the run like SIGTERM: with a checkpoint.
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGHUP, on_stop_signal);
  // Test hook: PERIPORO_TEST_STOP_AFTER_STEPS=N sends SIGTERM (or the signal number in
  // PERIPORO_TEST_STOP_SIGNAL) to this process after step N of the main run (stage:N: of a
  // stage), so that tests interrupt a run at a known step through the real signal path.
  const std::string stop_after = std::getenv("PERIPORO_TEST_STOP_AFTER_STEPS") ? std::getenv("PERIPORO_TEST_STOP_AFTER_STEPS") : "";
  const bool stop_in_stage = stop_after.rfind("stage:", 0) == 0;
  const long stop_step = stop_after.empty() ? -1 : std::atol(stop_after.c_str() + (stop_in_stage ? 6 : 0));
  const int stop_with = std::getenv("PERIPORO_TEST_STOP_SIGNAL") ? std::atoi(std::getenv("PERIPORO_TEST_STOP_SIGNAL")) : SIGTERM;
  int stopped = 0;
  std::size_t reported = 0;  // stage reports printed so far
  auto main_start = start;   // the main run's first step (after any stage)
  unsigned long long main_start_bytes = comm.sent_bytes();
  bool in_stages = !sim.stages.empty() && !restarting;
  const long first_step = sim.model.step;  // 0, or the checkpoint's step on a restart
  try {
    stopped = sim.run(dir, [&](const Progress& p) {
      if (in_stages && p.stage.empty()) {
        in_stages = false;
        main_start = std::chrono::steady_clock::now();
        main_start_bytes = comm.sent_bytes();
      }
      for (; reported < sim.stage_reports.size(); ++reported) {
        const StageReport& r = sim.stage_reports[reported];
        progress.finish();
        if (!options.quiet && reporter())
          std::cout << "stage      " << r.name << " done: " << r.steps << " steps, kinetic energy " << r.kinetic_energy
                    << " J, out-of-balance " << r.out_of_balance << (r.moved > 0 ? ", re-referenced" : "") << "\n";
      }
      progress.update(p);
      if (p.stage.empty() != stop_in_stage && p.step == stop_step) std::raise(stop_with);
    }, control);
  } catch (const RunError& e) {
    progress.finish();
    if (reporter()) std::cerr << "periporo: run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "periporo: run failed: " << e.what() << "\n";
    return 1;
  }
  progress.finish();
  if (stopped) {
    if (!restarting && sim.stage_reports.size() < sim.stages.size()) {  // stages are not checkpointed
      if (reporter()) std::cerr << "periporo: stopped by signal " << stopped << " during stage '"
                << sim.stages[sim.stage_reports.size()].name << "' (t = " << sim.model.time
                << " s); no checkpoint is written before the main run begins: run the scene again (--overwrite reuses this folder)\n";
    } else {
      if (reporter()) std::cerr << "periporo: stopped by signal " << stopped << " at step " << sim.model.step << " (t = "
                << sim.model.time << " s); checkpoint " << (dir / sim.checkpoint.file).string()
                << " written; continue with --restart\n";
    }
    return 128 + stopped;
  }
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - main_start).count();
  const double staged = std::chrono::duration<double>(main_start - start).count();
  // The steps this invocation took: after a restart, those since the checkpoint.
  const long steps = std::max(1L, sim.model.step - first_step);
  const double bond_steps = double(global_bond_count(sim.model)) * double(steps);
  char line[320];
  std::snprintf(line, sizeof line, "done       %ld steps in %.3f s (%.1f ns per bond per step)%s%s\n", steps, seconds,
                1e9 * seconds / bond_steps,
                staged > 0 ? (", after " + std::to_string(staged).substr(0, 6) + " s of stages").c_str() : "",
                first_step > 0 ? (", restarted at step " + std::to_string(first_step)).c_str() : "");
  if (comm.distributed()) {  // the halo (and contact) messages of the main run, per step
    const double bytes = comm.max(double(comm.sent_bytes() - main_start_bytes) / double(steps));
    std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line),
                  "halo       %.1f kB sent per step by the busiest rank (point to point)\n", bytes / 1e3);
  }
  if (!options.quiet && reporter()) std::cout << line;
  if (reporter()) std::ofstream(dir / "run_info.txt", std::ios::app) << line;
  return 0;
}

}  // namespace periporo::app
