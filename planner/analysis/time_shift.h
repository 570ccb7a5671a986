// Time-shift dominance: when a task's dynamics do not depend on when things
// happen, except that later is never cheaper and never allows more.
//
// Then a state A dominates a state B that is the same up to a shift: B
// happens delta >= 0 later, its clock-like fluents are rate * delta higher,
// and the fluents compared with them (the rover's next-tick) are shifted by
// as much. Every continuation of B, moved delta earlier, is a continuation
// of A: events and processes behave alike, because they only compare shifted
// fluents with each other (clock >= next-tick). It reaches the goal sooner
// and meets every deadline B meets (clock <= t-max only gets easier
// earlier). It costs no more, because the metric's rate only grows with the
// shift (the rover's P^2 / (t-max - clock)). So A, with no higher g, is at
// least as good, and the search keeps the earlier of two such states.
//
// The analysis proves this from the task's expressions, not from running it:
//  - no timed effects (they happen at absolute times). Durative actions are
//    covered [ShiftedStarts]: their conditions are tests that must hold,
//    their effects and rates obey the rules below, their durations read
//    neither the time nor S, and the state key holds how long each running
//    instance has run, not when it started (state_registry.h), so an
//    instance started delta later in B ends delta later;
//  - the shifted fluents S are the clock-like fluents (task_bounds.h) plus
//    every fluent compared with one, which must change only by increase or
//    decrease by constants; each moves at its clock's rate;
//  - a comparison reading S is linear in S (with the rest of the expression
//    free of S), and under the shift its value moves by the sum of
//    coefficient * rate. Where the rest of the task reacts to it (events,
//    processes, effect conditions, axioms) that sum must be 0. In tests that
//    must hold (action preconditions, goal, global constraints) it may also
//    make the test harder (clock <= t-max);
//  - no effect value and no rate reads S, except the metric accumulator's,
//    whose rate must not decrease under the shift: a non-negative S-free
//    numerator over a positive denominator that falls with the shift;
//  - nothing reads the time itself, except a total-time metric.
// Anything else turns the shift off.
#pragma once

#include <string>
#include <vector>

#include "core/task/task.h"
#include "planner/analysis/task_bounds.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

struct TimeShift {
  bool enabled = false;
  std::vector<double> rate;  // by NumVarId: growth per second of shift (0: not shifted)
  std::string why_not;       // when disabled: the first reason found
};

TimeShift find_time_shift(const core::Task& task, const VariableRoles& roles, const TaskBounds& bounds);

}  // namespace pddl::planner
