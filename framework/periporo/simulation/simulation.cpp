#include "periporo/simulation/simulation.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "periporo/base/error.hpp"
#include "periporo/checkpoint/checkpoint.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/simulation/re_reference.hpp"

namespace periporo {

namespace {
// The signal that stops the run, 0 if none. On several ranks each rank may see the
// signal at a different step: they agree on it (the highest) so that all stop together.
int stop_requested(const RunControl& control) {
  const int mine = control.stop_signal ? static_cast<int>(*control.stop_signal) : 0;
  const Communicator& comm = Communicator::world();
  return comm.distributed() ? static_cast<int>(comm.max(mine)) : mine;
}
}  // namespace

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
  model.refresh_point_stress();  // the outputs read P_i
  for (const auto& f : model.fields) f->update_outputs(model);
  for (auto& d : diagnostics) d->update(model);
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (due[k]) outputs[k].output->write(model);
}

int Simulation::run_stages(const std::filesystem::path& directory,
                           const std::function<void(const Progress&)>& progress, const RunControl& control) {
  std::ofstream csv(directory / "stages.csv");
  csv << "stage,steps,time_step,kinetic_energy,out_of_balance,re_referenced_spacings\n";
  double start = 0;
  for (const auto& s : stages) start -= s.duration;
  model.time = start;
  for (auto& stage : stages) {
    const long steps = static_cast<long>(std::ceil(stage.duration / stage.time_step - 1e-9));
    const double end = model.time + stage.duration;
    model.step = 0;
    const auto fail = [&](const std::string& why) {
      std::ostringstream msg;
      msg << stage.where << ": stage '" << stage.name << "' failed at step " << model.step << " (t = " << model.time
          << " s): " << why << "\nno output was written: outputs begin with the main run at t = 0";
      throw RunError(msg.str());
    };
    try {
      fire_due_events(events, model, model.time, stage.time_step);
      stage.integrator->initialize(model);
      for (long n = 0; n < steps; ++n) {
        if (const int signal = stop_requested(control)) return signal;
        // The last step lands on the stage's end exactly (no drift of the time origin).
        const double dt = n + 1 == steps ? end - model.time : stage.time_step;
        if (fire_due_events(events, model, model.time, dt)) {
          model.compute_body_force(model.time);
          model.assemble_acceleration(model.time);
        }
        stage.integrator->step(model, dt);
        if (progress) progress({stage.name, model.step, steps, model.time, end});
      }
    } catch (const RunError& e) {
      fail(e.what());
    }
    model.time = end;
    StageReport report;
    report.name = stage.name;
    report.steps = steps;
    report.kinetic_energy = model.kinetic_energy();
    report.out_of_balance = out_of_balance_ratio(model);
    if (stage.equilibrium_tolerance > 0 && !(report.out_of_balance <= stage.equilibrium_tolerance)) {
      std::ostringstream why;
      why << "not in equilibrium at its end: out-of-balance ratio " << report.out_of_balance << " > tolerance "
          << stage.equilibrium_tolerance << " (kinetic energy " << report.kinetic_energy
          << " J); lengthen the stage or change its damping";
      fail(why.str());
    }
    if (stage.re_reference) {
      report.moved = re_reference(model);
      if (report.moved > 1.0) {
        std::ostringstream why;
        why << "it displaced points by " << report.moved
            << " spacings; re-referencing assumes small equilibration strains (bond families are kept)";
        fail(why.str());
      }
    }
    csv << stage.name << ',' << report.steps << ',' << stage.time_step << ',' << report.kinetic_energy << ','
        << report.out_of_balance << ',' << report.moved << '\n';
    stage_reports.push_back(report);
  }
  model.time = 0;
  model.step = 0;
  return 0;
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
  // P_i on bonds is a family average for outputs alone: computed when something is
  // written, unless a diagnostic reads it every step. Every exit leaves it up to date.
  struct PointStress {
    Model& m;
    ~PointStress() {
      m.defer_point_stress = false;
      m.refresh_point_stress();
    }
  } point_stress{model};
  model.defer_point_stress = diagnostics.empty();
  // (Collective on several ranks: rank 0 writes the one-rank file, docs/parallel.md.)
  const auto save = [&] {
    model.refresh_point_stress();
    write_checkpoint(*this, control.scene_text, directory / checkpoint.file);
  };
  // On a failure the model holds its last good state: write it everywhere, then stop.
  const auto stop_with_last_good_state = [&](const RunError& e) {
    model.refresh_point_stress();
    for (const auto& f : model.fields) f->update_outputs(model);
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
  if (control.resume) {
    // The events that fired before the checkpoint's step: replay them on the boundary set
    // (the checkpointed accelerations already include their effect).
    fire_due_events(events, model, model.time - time_step, time_step);
  } else if (!stages.empty()) {
    if (const int signal = run_stages(directory, progress, control)) return signal;
  }
  if (!control.resume) {
    for (const auto& [dof, v] : initial_velocity) model.velocity[dof] = v;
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
    if (const int signal = stop_requested(control)) {
      save();
      for (auto& o : outputs) o.output->close();
      return signal;
    }
    for (auto& d : diagnostics) d->before_step(model);
    try {
      if (fire_due_events(events, model, model.time, time_step)) {
        model.compute_body_force(model.time);
        model.assemble_acceleration(model.time);
      }
      // The last step lands on end_time exactly, also when time_step does not divide it.
      integrator->step(model, n + 1 == steps ? end_time - model.time : time_step);
    } catch (const RunError& e) {
      stop_with_last_good_state(e);  // the integrator left the model at the start of the step
    }
    const bool last = n + 1 == steps;
    // The final write happens once: write_due_outputs writes when due or final.
    write_due_outputs(last);
    if (checkpoint.periodic && checkpoints.due(model.step, model.time, time_step)) save();
    if (progress) progress({"", model.step, steps, model.time, end_time});
  }
  for (auto& o : outputs) o.output->close();
  return 0;
}

}  // namespace periporo
