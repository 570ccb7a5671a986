// States as JSON, and perturbations of them: how a person (planner
// --policy --state), a sample file (planner --universal-samples) and the
// validator's closed loop (validate --policy --perturb) name a state.
//
//   {"time": 10, "atoms": ["running", "ready"], "fluents": {"d": 81.5, "v": 9},
//    "fired": ["control-tick"], "running": [{"action": "heat", "start": 4, "duration": 6}],
//    "timed_applied": 0}
//
// Every member is optional: a state is read on top of a base state (the
// task's initial state), "atoms" lists every non-derived atom that holds (the
// others do not), "fluents" changes only the fluents it names.
//
// A perturbation changes fluents by name: "d+s=+3,charge=-40,v=5" adds 3 to
// d and to s, takes 40 from charge and sets v to 5 (a leading sign means a
// change, none a value). A range "d+s=-3:3,v=-1.5:1.5:0.75" draws each change
// uniformly from [lo, hi] (on multiples of the step from lo, if one is
// given), from a seeded generator of our own, so that the planner and the
// validator draw the same numbers on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/task/state.h"
#include "core/task/task.h"

namespace pddl::core::policy {

// Reads `j` on top of `base`; PolicyError (policy_table.h) for an unknown
// name or a value of the wrong type.
State state_from_json(const Task& task, const nlohmann::json& j, const State& base);
// Every member, with exact values (17 significant digits).
nlohmann::json state_to_json(const Task& task, const State& state);

struct Perturbation {
  std::vector<NumVarId> vars;
  std::string names;  // as written: "d+s"
  bool relative = true;
  double value = 0.0;
};

struct PerturbRange {
  std::vector<NumVarId> vars;
  std::string names;
  double lo = 0.0, hi = 0.0, step = 0.0;  // step 0: any value
};

std::vector<Perturbation> parse_perturbation(const Task& task, const std::string& text);
std::vector<PerturbRange> parse_ranges(const Task& task, const std::string& text);

// A uniform number in [0, 1) that depends only on (seed, index, stream).
double seeded_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t stream);

// Start `index` of a seeded random series: one change per range.
std::vector<Perturbation> random_perturbation(const std::vector<PerturbRange>& ranges, std::uint64_t seed,
                                              std::uint64_t index);

void apply_perturbation(const std::vector<Perturbation>& p, State& state);
std::string to_string(const std::vector<Perturbation>& p);  // "d+s=+3,charge=-40"

}  // namespace pddl::core::policy
