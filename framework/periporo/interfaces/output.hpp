// Outputs write results (VTK series, CSV histories, ...). The core decides *when*
// (the schedule attributes common to every output); an output decides *what* and *how*.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periporo {

class Model;
class SetupContext;

class Output {
 public:
  virtual ~Output() = default;
  // Resolves regions and checks requested fields (before anything is written).
  virtual void bind(const SetupContext& /*context*/) {}
  // Point fields this output will ask for (before bind); fields provided by a registered
  // diagnostic make the scene create that diagnostic.
  virtual std::vector<std::string> requested_fields() const { return {}; }
  // Whether this output needs the energy ledger (kinetic, strain, external work).
  virtual bool needs_energy() const { return false; }
  // The files and folders it creates in the output folder, as names relative to it (the
  // scene refuses names that would leave the folder and two outputs claiming one name).
  virtual std::vector<std::string> files() const { return {}; }
  // Creates its files inside the run's output folder.
  virtual void open(const std::filesystem::path& directory) = 0;
  virtual void write(const Model& model) = 0;
  // Continues the files of an interrupted run in `directory` after a restart at
  // model.step: keeps what was written up to that step, drops anything later.
  virtual void resume(const std::filesystem::path& directory, const Model& model) = 0;
  virtual void close() {}
};

}  // namespace periporo
