#include "periporo/simulation/simulation.hpp"

#include <cmath>
#include <sstream>

#include "periporo/base/error.hpp"
#include "periporo/checkpoint/checkpoint.hpp"

namespace periporo {

long Simulation::total_steps() const {
  return static_cast<long>(std::ceil(end_time / time_step - 1e-9));
}

void Simulation::write_due_outputs(bool final_step) {
  std::vector<bool> due(outputs.size());
  bool any = false;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    due[k] = outputs[k].schedule.due(model.step, model.time, time_step) || final_step;
    any = any || due[k];
  }
  if (!any) return;
  for (auto& d : diagnostics) d->update(model);
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (due[k]) outputs[k].output->write(model);
}

int Simulation::run(const std::filesystem::path& directory,
                    const std::function<void(const Progress&)>& progress, const RunControl& control) {
  for (auto& o : outputs) model.energy.enabled = model.energy.enabled || o.output->needs_energy();
  const long steps = total_steps();
  Schedule checkpoints = checkpoint.schedule;
  if (control.resume) {
    // Bring every schedule to where it was at the checkpoint step (they depend only on
    // the sequence of (step, time) pairs, which is replayed exactly), then let the
    // outputs drop whatever they wrote after the checkpoint.
    double t = 0;
    for (long n = 0; n <= model.step; ++n) {
      for (auto& o : outputs) o.schedule.due(n, t, time_step);
      checkpoints.due(n, t, time_step);
      t += time_step;
    }
    for (auto& o : outputs) o.output->resume(directory, model);
  }
  const auto save = [&] { write_checkpoint(*this, control.scene_text, directory / checkpoint.file); };
  // On a failure the model holds its last good state: write it everywhere, then stop.
  const auto stop_with_last_good_state = [&](const RunError& e) {
    for (auto& d : diagnostics) d->update(model);
    for (auto& o : outputs) o.output->write(model);
    for (auto& o : outputs) o.output->close();
    save();
    std::ostringstream msg;
    msg << e.what() << "\ntime step " << time_step << " s [" << time_step_origin
        << "]\nthe last good state (step " << model.step << ", t = " << model.time
        << " s) was written to every output and to " << checkpoint.file;
    throw RunError(msg.str());
  };
  if (!control.resume) {
    for (auto& o : outputs) o.output->open(directory);
    try {
      integrator->initialize(model);
    } catch (const RunError& e) {
      stop_with_last_good_state(e);
    }
    write_due_outputs(steps == 0);
    if (checkpoint.periodic) checkpoints.due(model.step, model.time, time_step);
  }
  for (long n = model.step; n < steps; ++n) {
    if (control.stop_signal && *control.stop_signal) {
      save();
      for (auto& o : outputs) o.output->close();
      return *control.stop_signal;
    }
    for (auto& d : diagnostics) d->before_step(model);
    try {
      integrator->step(model, time_step);
    } catch (const RunError& e) {
      stop_with_last_good_state(e);  // the integrator left the model at the start of the step
    }
    const bool last = n + 1 == steps;
    // The final write happens once: write_due_outputs writes when due or final.
    write_due_outputs(last);
    if (checkpoint.periodic && checkpoints.due(model.step, model.time, time_step)) save();
    if (progress) progress({model.step, steps, model.time, end_time});
  }
  for (auto& o : outputs) o.output->close();
  return 0;
}

}  // namespace periporo
