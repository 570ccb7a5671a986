// Internal to the grounder: the diagnostics about fluent values that PDDL
// leaves to the reader. A fluent with no value in :init is undefined until an
// effect gives it one (docs/semantics.md, [UnassignedFluent]); an initial
// value must be a finite number; a fluent given two values in :init keeps the
// last, as VAL does.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/ground/ground_compile.h"
#include "core/task/task.h"
#include "core/typecheck/typecheck.h"
#include "parser/ast.h"
#include "parser/diagnostics.h"

namespace pddl::core::grounding {

// "(energy rover1)": a ground fluent as messages name it.
std::string fluent_text(const SymbolTable& symbols, const Key& key);

// The initial value `value` of `fluent`, which must be a finite number: 1/0,
// the root of a negative number and the like are an error located at the
// innermost sub-expression that is not a number. Returns false after the error.
bool check_finite_init(Compiler& compiler, const ast::Expr& value, const std::string& fluent,
                       DiagnosticSink& sink);

// What the grounder knows about the fluents once every operator is grounded.
struct UnvaluedInput {
  const Task& task;                        // provisional fluent ids
  const KeyTable& numvars;
  const FluentReads& reads;
  const SymbolTable& symbols;
  const std::optional<ast::Metric>& metric;
};

// Diagnoses the fluents that have no value in :init (`initial`, by
// provisional id, NaN = none):
// - a metric that can only be undefined is an error naming the fluent;
// - a fluent only increased or decreased and read by nothing but the metric
//   (a cost counter) starts at 0, which is what VAL's reading gives it after
//   its first increase; a warning says so and `initial` is set;
// - any other fluent that is read gets a warning at its first read.
// Returns false after an error.
bool check_unvalued_fluents(const UnvaluedInput& in, std::vector<double>& initial,
                            DiagnosticSink& sink);

}  // namespace pddl::core::grounding
