// Hints for a plan step whose condition failed, for people who write plans
// by hand. VAL's ordering puts the steps at an instant before the events that
// instant triggers, so a step written at the very time an event makes its
// condition true fails ("(ready) becomes true at t=1 by event control-tick,
// which fires after the steps at t=1; schedule it at 1.001"); and a step may
// miss the window in which its condition holds by less than the plan's
// tolerance. ordering_hint() replays the steps before the failing one, lets
// time pass from the tolerance before the step's time to the tolerance after
// it, and says when the condition does hold.
#pragma once

#include <string>
#include <vector>

#include "core/sim/replay.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::validator {

// `plan`: the resolved steps in time order; `failed`: the index of the step
// whose precondition (or at-start condition) failed, as `outcome` says.
// `tolerance`: the plan tolerance (VAL's -t). "" when there is nothing to say.
std::string ordering_hint(const core::Task& task, const std::vector<core::ResolvedStep>& plan,
                          std::size_t failed, const core::SimOptions& options, double tolerance,
                          const core::Outcome& outcome);

}  // namespace pddl::validator
