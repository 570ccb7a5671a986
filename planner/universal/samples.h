// Perturbed starts drawn from the table's own states, for closed-loop
// checks (`planner --universal T --universal-samples FILE`; `validate
// --policy T --starts FILE` runs them).
//
// Sample i takes a decision instant of the nominal run (the table's
// decisions from the initial state), and draws, uniformly, one of the
// explored states at that instant that share the nominal state's discrete
// part (atoms, running actions, events fired now) and whose ranged fluents
// differ from the nominal's by amounts within the ranges. That state is
// rebuilt exactly (explore.h: reconstruct). A ranged fluent keyed as safe
// (the rover's charge) does not pick states; it is changed afterwards by a
// drawn amount, which keeps the state in its cell. So every start is a
// state the system really reaches, off the nominal run, and known exactly:
// the table's claim about it can be checked to the simulator's accuracy. A
// perturbation the system cannot reach (off its lattice of speeds, say) is
// outside any table built from the initial state; `--universal-starts`
// makes it a start of its own.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "planner/universal/cost_to_go.h"
#include "planner/universal/explore.h"

namespace pddl::planner::universal {

struct SampleOptions {
  std::string out;           // --universal-samples FILE (JSON lines)
  std::size_t count = 1000;  // --samples N
  std::uint64_t seed = 1;    // --sample-seed S
  std::string ranges = "d+s=-3:3,v=-1.5:1.5,charge=-40:0";  // --sample-range
};

// Writes one JSON line per sample: {"sample", "time", "candidates",
// "perturbation": {fluent: change}, "cost_to_go" (null: no plan), "state"}.
// Returns how many were written (a sample with no candidate is skipped).
std::size_t write_samples(const core::Task& task, core::Simulator& sim, const ExploredGraph& graph,
                          const CostToGo& j, const SampleOptions& options, double horizon, std::ostream& err);

}  // namespace pddl::planner::universal
