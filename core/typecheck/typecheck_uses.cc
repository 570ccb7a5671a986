// Which predicates and functions a problem's goal, metric and constraints
// mention, for the lenient reading of undeclared facts in :init.
#include "core/typecheck/typecheck.h"

namespace pddl::core {

namespace {

void expr_names(const ast::Expr& e, std::set<std::string>& out) {
  if (e.kind == ast::ExprKind::APPLY || e.kind == ast::ExprKind::NAME) out.insert(e.name);
  for (const ast::Expr& a : e.args) expr_names(a, out);
}

void condition_names(const ast::Condition& c, std::set<std::string>& out) {
  if (c.kind == ast::ConditionKind::ATOM) out.insert(c.name);
  for (const ast::Expr& a : c.args) expr_names(a, out);
  for (const ast::Condition& k : c.kids) condition_names(k, out);
}

}  // namespace

std::set<std::string> names_read_by_problem(const ast::Problem& problem) {
  std::set<std::string> out;
  if (problem.goal) condition_names(*problem.goal, out);
  if (problem.metric) expr_names(problem.metric->expr, out);
  for (const ast::GlobalConstraint& g : problem.global_constraints) condition_names(g.condition, out);
  return out;
}

}  // namespace pddl::core
