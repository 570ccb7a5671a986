// Reading a grounded task's discrete and continuous changes one block at a
// time: what the dwell landmark and the kinematic bound check, step by step.
#pragma once

#include <optional>
#include <vector>

#include "core/task/task.h"

namespace pddl::planner {

// One discrete effect block and the precondition of its owner (nullptr for
// timed effects, which have none). `action` is true for an action's blocks.
struct Block {
  const core::EffectSet* effect;
  const core::Condition* pre;
  bool timed = false;
  bool action = false;
};

std::vector<Block> all_blocks(const core::Task& task);

// The numeric effect of e on v, or nullptr.
const core::NumericEffect* effect_on(const core::EffectSet& e, core::NumVarId v);

// `assign v c` with c a constant.
bool is_constant_assign(const core::NumericEffect& n);

// The rate expression process p gives v (out = nullptr: none). False when p
// gives v more than one rate.
bool rate_of(const core::Process& p, core::NumVarId v, const core::NumExpr*& out);

// Does some durative action change v continuously?
bool durative_changes(const core::Task& task, core::NumVarId v);

// The fluent e is exactly (one VAR instruction), if it is one.
std::optional<core::NumVarId> single_fluent(const core::NumExpr& e);

}  // namespace pddl::planner
