// HDF5 checkpoints: the complete state of a run (points, material states, time, step,
// energy ledger) with the scene and the program version, written atomically (a temporary
// file renamed over the previous checkpoint). Restarting from one continues the run bit
// for bit. HDF5 headers stay inside checkpoint.cpp.
#pragma once

#include <filesystem>
#include <string>

namespace periporo {

class Simulation;

struct CheckpointInfo {
  std::string version;
  std::string scene;  // the scene text the run was built from (after overrides)
  long step = 0;
  double time = 0;
};

// Writes file.tmp, then renames it to file.
void write_checkpoint(const Simulation& simulation, const std::string& scene_text,
                      const std::filesystem::path& file);
CheckpointInfo read_checkpoint_info(const std::filesystem::path& file);
// Why a checkpoint's step or time does not belong to the run of `simulation` (empty if it does).
std::string checkpoint_outside_run(const CheckpointInfo& info, const Simulation& simulation);
// Restores the state into a simulation built from the same scene; throws InputError if the
// checkpoint does not fit it (point count, materials, state sizes).
void restore_checkpoint(Simulation& simulation, const std::filesystem::path& file);

}  // namespace periporo
