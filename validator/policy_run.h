// A universal plan (core/policy) run as a controller in the validator's
// continuous-time simulation: `validate DOMAIN PROBLEM --policy TABLE`.
//
// The controller decides at the decision instants of the table's grid
// (multiples of dt). At each one it first lets what is due at that instant
// happen (Simulator::settle: events that time passing triggered there, ends
// of durative actions), then looks the state up and applies the decision:
// a snap as its own happening (then it looks again, at the same instant), or
// waiting to the next instant. VAL applies a plan's step at t before the
// events triggered at t, which is why the planner writes a step that relies
// on such an event an epsilon after the tick (planner/output/plan_writer.h);
// the controller acts just after them, at the same t: the limit of that
// epsilon going to 0, and the order in which the planner's model (the
// SEQUENTIAL reading) took the decision. docs/universal.md says more.
//
// A run starts from the initial state, or is perturbed at a decision instant
// of the nominal (unperturbed) run: its fluents are changed there
// (core/policy/state_json.h) and the controller carries on. Each run reports
// whether the goal was reached, the metric paid from the start, the table's
// cost to go at the start, and the first violation or the state that fell
// outside the table.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/policy/lookup.h"
#include "core/policy/state_json.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::validator {

struct ClosedLoopOptions {
  core::SimOptions sim;  // the validator's: VAL ordering, its scan step, integrator, slack
  // Fixed perturbation (empty: none) applied at perturb_at.
  std::vector<core::policy::Perturbation> perturb;
  // Starts given whole (JSON lines with a "state" member; planner --universal-samples).
  std::vector<core::State> starts;
  std::vector<std::string> start_labels;  // by start: how it differs from the nominal run (may be empty)
  // Seeded random perturbations: `random` runs, each change drawn from its range.
  std::vector<core::policy::PerturbRange> ranges;
  std::size_t random = 0;
  std::uint64_t seed = 1;
  // The decision instant of the perturbation (s); negative: drawn at random
  // among the nominal run's instants.
  double perturb_at = 0.0;
  // The cost paid agrees with the table's cost to go when they differ by at
  // most this, relative to max(1, |cost to go|).
  double cost_tolerance = 1e-6;
  std::size_t max_snaps_per_instant = 64;
  // Keep the fluents at every decision instant and every record_step
  // seconds in between (plots).
  bool record = false;
  double record_step = 0.1;
};

enum class RunOutcome : std::uint8_t {
  GOAL,       // the table said the goal was reached, and it holds
  NO_PLAN,    // the table says no goal is reachable from the state
  OUTSIDE,    // a state the table does not hold
  VIOLATION,  // the simulator reported a violation
  LIMIT,      // too many snaps at one instant
};

const char* to_string(RunOutcome o);

struct ClosedLoopRun {
  std::string start = "initial state";
  double start_time = 0.0;
  core::State start_state;
  std::string perturbation;  // as text, empty for none
  bool start_in_table = false;
  bool start_invalid = false;  // the start violates a global constraint: no state of the task, no claim
  double table_cost = std::numeric_limits<double>::quiet_NaN();  // at the start; +inf: none
  RunOutcome outcome = RunOutcome::OUTSIDE;
  double cost = std::numeric_limits<double>::quiet_NaN();  // metric paid from the start
  double end_time = 0.0;
  std::string message;  // the violation, or the state outside the table
  // The violation is a comparison that failed by rounding alone (off by at
  // most 1e-9 relative): a decision the planner took on an exact boundary
  // (the rover arriving at d = d-final + tol on its lattice of distances),
  // which the validator's own rounding puts a hair outside.
  bool boundary = false;
  std::size_t decisions = 0, neighbour_lookups = 0;
  double max_offset_cells = 0.0;  // the largest |offset| of a looked-up state, in cells
  std::vector<double> times;                 // record only
  std::vector<std::vector<double>> values;   // record only: by sample, by NumVarId

  // Did the run do what the table said? (Not asked when the start is
  // outside the table: the table claims nothing there.)
  bool claims() const { return start_in_table; }
  bool agrees(double tolerance) const;
};

class ClosedLoop {
 public:
  ClosedLoop(const core::Task& task, const core::policy::PolicyLookup& lookup, const ClosedLoopOptions& options);

  // The nominal run, then the fixed perturbation's (if any), then the
  // random ones.
  std::vector<ClosedLoopRun> run_all();
  // One run, perturbed by `p` at decision instant `at` (no perturbation: p empty).
  ClosedLoopRun run(const std::vector<core::policy::Perturbation>& p, double at);
  // One run from a given state at a decision instant (a sample file's start).
  ClosedLoopRun run_from(const core::State& start, const std::string& label);

 private:
  // Drives `s` by the table until the run ends, or until the decision
  // instant `pause_at` (>= 0) is reached (then returns false, before
  // deciding there).
  bool drive(core::State& s, core::policy::Arrival& arrival, double pause_at, ClosedLoopRun& run);
  bool decide(core::State& s, core::policy::Arrival& arrival, std::size_t& snaps_here, ClosedLoopRun& run);
  // Looks the start up, then drives to the end and counts the cost.
  void finish(core::State& s, core::policy::Arrival arrival, ClosedLoopRun& run);
  double path_metric(const core::State& s) const;
  void sample(const core::State& s, ClosedLoopRun& run) const;

  // Samples time passing into the run being driven (record only).
  class Recorder : public core::TraceSink {
   public:
    ClosedLoopRun* run = nullptr;
    void on_sample(double time, const core::State& state) override;
    void on_happening(core::Subject subject, std::int32_t index, double time, const core::State& state) override;
  };

  const core::Task& task_;
  const core::policy::PolicyLookup& lookup_;
  ClosedLoopOptions options_;
  core::Simulator sim_;
  Recorder recorder_;
};

}  // namespace pddl::validator
