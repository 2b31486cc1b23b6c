#include "periporo/simulation/simulation.hpp"

#include <cmath>
#include <sstream>

#include "periporo/base/error.hpp"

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

void Simulation::run(const std::filesystem::path& directory,
                     const std::function<void(const Progress&)>& progress) {
  for (auto& o : outputs) model.energy.enabled = model.energy.enabled || o.output->needs_energy();
  for (auto& o : outputs) o.output->open(directory);
  integrator->initialize(model);
  const long steps = total_steps();
  write_due_outputs(steps == 0);
  for (long n = 0; n < steps; ++n) {
    for (auto& d : diagnostics) d->before_step(model);
    try {
      integrator->step(model, time_step);
    } catch (const RunError& e) {
      // The integrator left the model at the start of the failed step: write it.
      for (auto& d : diagnostics) d->update(model);
      for (auto& o : outputs) o.output->write(model);
      for (auto& o : outputs) o.output->close();
      std::ostringstream msg;
      msg << e.what() << "\ntime step " << time_step << " s [" << time_step_origin
          << "]\nthe last good state (step " << model.step << ", t = " << model.time
          << " s) was written to every output";
      throw RunError(msg.str());
    }
    const bool last = n + 1 == steps;
    // The final write happens once: write_due_outputs writes when due or final.
    write_due_outputs(last);
    if (progress) progress({model.step, steps, model.time, end_time});
  }
  for (auto& o : outputs) o.output->close();
}

}  // namespace periporo
