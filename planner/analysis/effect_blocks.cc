#include "planner/analysis/effect_blocks.h"

namespace pddl::planner {

std::vector<Block> all_blocks(const core::Task& task) {
  std::vector<Block> out;
  for (const auto& a : task.actions)
    for (const auto& e : a.effects) out.push_back({&e, &a.precondition, false, true});
  for (const auto& ev : task.events)
    for (const auto& e : ev.effects) out.push_back({&e, &ev.precondition});
  for (const auto& d : task.durative_actions) {
    for (const auto& e : d.start_effects) out.push_back({&e, &d.at_start});
    for (const auto& e : d.end_effects) out.push_back({&e, &d.at_end});
  }
  for (const auto& t : task.timed_effects) out.push_back({&t.effect, nullptr, true});
  return out;
}

const core::NumericEffect* effect_on(const core::EffectSet& e, core::NumVarId v) {
  for (const auto& n : e.numeric)
    if (n.var == v) return &n;
  return nullptr;
}

bool is_constant_assign(const core::NumericEffect& n) {
  return n.op == core::AssignOp::ASSIGN && n.value.is_constant();
}

bool rate_of(const core::Process& p, core::NumVarId v, const core::NumExpr*& out) {
  out = nullptr;
  for (const auto& r : p.rates) {
    if (r.var != v) continue;
    if (out) return false;
    out = &r.rate;
  }
  return true;
}

bool durative_changes(const core::Task& task, core::NumVarId v) {
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == v) return true;
  return false;
}

std::optional<core::NumVarId> single_fluent(const core::NumExpr& e) {
  if (e.code.size() != 1 || e.code[0].op != core::Op::VAR) return std::nullopt;
  return core::NumVarId(e.code[0].index);
}

}  // namespace pddl::planner
