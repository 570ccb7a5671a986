// Step sizes that would not let a replay end. The simulator checks the
// watched conditions every --step (or --discretise) seconds of the replay,
// and a trace keeps every --trace-step sample in memory; `--step 1e-300`
// over a plan of a second would never finish. validate refuses such options
// before replaying (a usage error naming the option); the fuzz target of the
// replay uses the same estimate.
#pragma once

#include <string>

#include "validator/check.h"
#include "validator/plan.h"

namespace pddl::validator {

inline constexpr double kMaxChecks = 1e8;        // --step, --discretise
inline constexpr double kMaxTraceSamples = 1e6;  // --trace-step (with --trace or --plot)

// How far the replay runs: the last step's end, the plan's end marker (with
// use_end_time) and the wait after it. Durations the plan leaves to the
// domain are not known here and not counted.
double replay_length(const Plan& plan, const CheckOptions& options);

// "" when every step size is fine, else the message, e.g. "--step 1e-300
// over the plan's 10 s is 1e+301 checks, more than 1e+08; give a larger --step".
std::string step_size_error(const Plan& plan, const CheckOptions& options);

}  // namespace pddl::validator
