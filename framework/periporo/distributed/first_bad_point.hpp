// A check that stops the run (an inverted point, a runaway speed) must stop every rank at
// the same step and name the point a one-rank run would name: the bad point of lowest
// global id over all ranks. Collective: every rank calls it after its own scan.
#pragma once

#include <functional>
#include <string>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

struct BadPoint {
  bool found = false;  // on some rank
  bool here = false;   // this rank owns it: it writes the message
  Size local = 0;      // its local index, when here
};

// `local_first` is the lowest owned local index this rank found bad, or point_count()
// when none.
BadPoint first_bad_point(const Model& m, Size local_first);

// Throws RunError on every rank: with `message` (non-empty on the rank that owns the bad
// point) on rank 0, which reports it, and a short note elsewhere.
[[noreturn]] void stop_every_rank(const std::string& message);

// Collective: returns if `failure` is empty on every rank; else throws RunError on every
// rank as stop_every_rank does, with the failure of the lowest rank that met one.
void stop_every_rank_if_any(const std::string& failure);

// Runs `work`, which may throw InputError on some ranks only (an expression evaluated
// at this rank's points); on several ranks every rank then throws RunError, as
// stop_every_rank_if_any (collective). On one rank it just runs `work`.
void stop_every_rank_on_input_error(const std::function<void()>& work);

// The same at the set-up: runs `work`, which may throw InputError on some ranks only (a check of the points this
// rank holds); on several ranks every rank then throws InputError, rank 0 with the
// message of the rank that met it (collective). On one rank it just runs `work`.
void agree_on_input_error(const std::function<void()>& work);

}  // namespace periporo
