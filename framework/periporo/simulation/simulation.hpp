// A runnable simulation: the model, its integrator, the time stepping and the outputs
// with their schedules. Built from a scene by SceneBuilder, or by hand in tests.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "periporo/base/schedule.hpp"
#include "periporo/interfaces/diagnostic.hpp"
#include "periporo/interfaces/integrator.hpp"
#include "periporo/interfaces/output.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/stage.hpp"

namespace periporo {

struct ScheduledOutput {
  std::string type;
  std::unique_ptr<Output> output;
  Schedule schedule;
};

// Periodic checkpoints, from the scene's <checkpoint> element.
struct CheckpointSettings {
  bool periodic = false;
  Schedule schedule;
  std::string file = "checkpoint.h5";  // inside the output folder
};

// How a run is driven from outside: interruption and restart.
struct RunControl {
  std::string scene_text;            // recorded in every checkpoint
  const volatile int* stop_signal = nullptr;  // non-zero: checkpoint and stop (signal number)
  bool resume = false;               // the model was restored: outputs continue their files
};

struct Progress {
  std::string stage;  // empty in the main run
  long step = 0;
  long total_steps = 0;
  double time = 0;
  double end_time = 0;
};

class Simulation {
 public:
  Model model;
  std::unique_ptr<Integrator> integrator;
  double time_step = 0;
  double end_time = 0;
  std::string time_step_origin;  // "scene" or "estimate x safety"
  std::vector<ScheduledOutput> outputs;
  std::vector<std::unique_ptr<Diagnostic>> diagnostics;  // only those an output asked for
  CheckpointSettings checkpoint;
  std::vector<Stage> stages;                // run before t = 0, in order
  std::vector<Event> events;
  std::vector<StageReport> stage_reports;   // filled as the stages finish
  // (dof, v): the scene's initial velocity, set at t = 0 after the stages (prescribed
  // motion then overwrites the components it holds).
  std::vector<std::pair<Size, double>> initial_velocity;

  long total_steps() const;
  // Runs the stages (writing their reports to stages.csv in `directory`, which must
  // exist), then opens the outputs, runs from t = 0 to end_time and closes them.
  // Returns 0, or the number of the signal that stopped the run (after a checkpoint; a
  // signal during a stage stops without one: the stages are rerun from the scene).
  int run(const std::filesystem::path& directory,
          const std::function<void(const Progress&)>& progress = {}, const RunControl& control = {});

 private:
  void write_due_outputs(bool final_step);
  // Returns the signal that interrupted the stages, or 0.
  int run_stages(const std::filesystem::path& directory, const std::function<void(const Progress&)>& progress,
                 const RunControl& control);
};

}  // namespace periporo
