// Stages and events: the parts of a run before and at its start that a scene composes.
//
// A stage is a preparatory run with its own integrator (for instance adaptive damping to
// reach equilibrium under gravity) that ends at t = 0, where the main run begins. Stages
// run one after another on negative times: with durations T1, T2 the first covers
// [-T1-T2, -T2), the second [-T2, 0). A stage may end by re-referencing (docs/theory.md
// 5.4, step 3: the equilibrated configuration becomes the reference, u = v = 0) and by
// checking equilibrium. (A stage's own stabilisation was tried and left out: the
// equilibrated state leans on the penalty forces, and switching G at t = 0 put it out
// of balance by 100 % of gravity in the Sainte-Monique slope.) Outputs and checkpoints belong to the main run only.
//
// An event changes the scene at a given time: it removes a named boundary condition
// (for instance the retaining support of a slope at t = 0), or it removes the points of a
// region from the body (an excavation, a toe block eroded away: mechanics/bond_failure.hpp
// remove_points). Events fire before the first step that starts at or after their time;
// outputs due at that time show the state before the event.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "periporo/base/types.hpp"
#include "periporo/interfaces/integrator.hpp"

namespace periporo {

class Model;

struct Stage {
  std::string name;
  std::unique_ptr<Integrator> integrator;
  double duration = 0;
  double time_step = 0;
  std::string time_step_origin;
  bool re_reference = false;
  // Largest accepted out-of-balance ratio at the end (0: reported, not checked).
  double equilibrium_tolerance = 0;
  std::string where;  // scene location, for messages
};

// What a stage reached, for the log and for tests.
struct StageReport {
  std::string name;
  long steps = 0;
  double kinetic_energy = 0;  // at the end of the stage, J (per unit thickness in 2D)
  double out_of_balance = 0;  // |L + b| on free dofs / |b| (|L| without body force), volume-weighted RMS
  double moved = 0;           // largest displacement component re-referenced, in spacings
};

struct Event {
  double time = 0;
  std::string remove_boundary;  // name of the boundary condition it removes, or
  std::string remove_region;    // name of the region whose points it removes
  std::vector<Index> points;    // that region's points
  std::string where;
  bool fired = false;
};

// The volume-weighted RMS of the out-of-balance force density L + b over the degrees of
// freedom that no boundary condition holds, divided by the RMS body force (by the RMS
// of L when there is none): 0 in equilibrium.
double out_of_balance_ratio(const Model& m);

// Fires the events due before a step starting at time t (with step dt). Returns true if
// any fired (the caller then recomputes the accelerations).
bool fire_due_events(std::vector<Event>& events, Model& m, double t, double dt);

}  // namespace periporo
