// Internal to the grounder: collecting the effects of one ground operator.
//
// An operator's effect tree is split by when it happens (instantly, at the
// start or at the end of a durative action, or continuously) and by its
// `when` condition; `#t` effects become rates.
#pragma once

#include <string>
#include <vector>

#include "core/ground/ground_compile.h"
#include "core/task/task.h"
#include "parser/ast.h"

namespace pddl::core::grounding {

// Element 0 of each list is the unconditional effect set; each `when` adds one.
struct EffectOut {
  std::vector<EffectSet> instant{EffectSet{}};  // actions and events
  std::vector<EffectSet> start{EffectSet{}};    // durative: at start
  std::vector<EffectSet> end{EffectSet{}};      // durative: at end
  std::vector<ContinuousEffect> continuous;     // processes, durative bodies
};

// Collects the effect `e` of an operator of kind `kind` under binding `b`.
// Errors (a discrete effect in a process, a non-linear #t ...) go through
// `c.error`, naming `where`.
void collect_effects(const ast::Effect& e, Binding& b, ast::OperatorKind kind, Compiler& c,
                     EffectOut& out, const std::string& where);

}  // namespace pddl::core::grounding
