#include "planner/analysis/progress_facts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/analysis_counts.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::Op;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The thresholds achievers need x to pass, and the fluents its rates read.
ProgressFluent needs_of(const core::Task& task, const ProgressFacts& f, core::NumVarId x) {
  const std::size_t n = task.numvar_names.size();
  ProgressFluent cand;
  cand.x = x;
  for (std::size_t g = 0; g < f.goal_atoms.size(); ++g) {
    for (std::size_t k = 0; k < f.achievers[g].size(); ++k) {
      for (const core::Comparison* cmp : top_level_comparisons(task.actions[f.achievers[g][k]].precondition)) {
        if (auto b = bound_on(*cmp, x.value(), n)) cand.needs.push_back({g, k, b->lower, b->root});
      }
    }
  }
  for (const auto& p : task.processes) {
    for (const auto& r : p.rates) {
      if (r.var != x) continue;
      for (const core::Instr& in : r.rate.code) {
        if (in.op == Op::VAR && std::find(cand.split_vars.begin(), cand.split_vars.end(), in.index) == cand.split_vars.end()) {
          cand.split_vars.push_back(in.index);
        }
      }
    }
  }
  return cand;
}

// Clock-like fluents that every achiever of a goal atom bounds from above.
std::vector<std::vector<double>> clock_bounds(const core::Task& task, const ProgressFacts& f,
                                              const std::vector<double>& clock_rate) {
  const std::size_t n = task.numvar_names.size();
  std::vector<std::vector<double>> out(f.goal_atoms.size(), std::vector<double>(n, kInf));
  for (std::size_t g = 0; g < f.goal_atoms.size(); ++g) {
    if (f.achievers[g].empty()) continue;
    for (std::size_t xi = 0; xi < n; ++xi) {
      if (std::isnan(clock_rate[xi]) || clock_rate[xi] <= 0) continue;
      double worst = -kInf;
      for (std::size_t a : f.achievers[g]) {
        double best = kInf;
        for (const core::Comparison* cmp : top_level_comparisons(task.actions[a].precondition)) {
          auto b = bound_on(*cmp, static_cast<std::int32_t>(xi), n);
          if (b && !b->lower) best = std::min(best, b->root);
        }
        worst = std::max(worst, best);
      }
      out[g][xi] = worst;
    }
  }
  return out;
}

// Per goal atom and achiever: the dwell landmark (needs a mode group), the
// progress the initial state still needs, and the kinematic chain.
void structure_of(const core::Task& task, const ProgressFacts& f, const TaskBounds& bounds,
                  const AtomGroup* modes, ProgressFluent& c) {
  const std::size_t goals = f.goal_atoms.size();
  c.landmark.resize(goals);
  c.chain.resize(goals);
  c.initial_need.resize(goals);
  const double x0 = task.initial_values[c.x.index()];
  for (std::size_t g = 0; g < goals; ++g) {
    const std::size_t k_count = f.achievers[g].size();
    c.landmark[g].resize(k_count);
    c.chain[g].resize(k_count);
    c.initial_need[g].assign(k_count, 0.0);
    for (std::size_t k = 0; k < k_count; ++k) {
      if (modes) c.landmark[g][k] = find_dwell_landmark(task, c.x, f.achievers[g][k], *modes, bounds.box);
      double most = 0.0;
      for (const ProgressFluent::Need& need : c.needs) {
        if (need.goal_atom != g || need.achiever != k) continue;
        most = std::max(most, need.from_below ? need.threshold - x0 : x0 - need.threshold);
      }
      c.initial_need[g][k] = most;
      if (!(most > 0.0) || !std::isfinite(most)) continue;
      const DwellLandmark* landmark = c.landmark[g][k] ? &*c.landmark[g][k] : nullptr;
      c.chain[g][k] = find_kinematic_chain(task, c.x, f.achievers[g][k], landmark, modes, bounds.box,
                                           bounds.clock_rate);
    }
  }
}

}  // namespace

bool implied_by(const Condition& c, core::AtomId atom) {
  switch (c.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::ATOM: return c.atom == atom;
    case Condition::Kind::AND:
      return std::all_of(c.kids.begin(), c.kids.end(), [&](const Condition& k) { return implied_by(k, atom); });
    case Condition::Kind::OR:
      return std::any_of(c.kids.begin(), c.kids.end(), [&](const Condition& k) { return implied_by(k, atom); });
    default: return false;
  }
}

int find_mode_group(const core::Task& task, const std::vector<AtomGroup>& groups, core::NumVarId accumulator) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    bool covers = true;
    for (const auto& proc : task.processes) {
      bool writes = std::any_of(proc.rates.begin(), proc.rates.end(), [&](const auto& r) { return r.var == accumulator; });
      if (!writes || proc.precondition.kind == Condition::Kind::TRUE) continue;
      covers = covers && std::any_of(groups[g].begin(), groups[g].end(),
                                     [&](core::AtomId m) { return implied_by(proc.precondition, m); });
    }
    if (covers) return static_cast<int>(g);
  }
  return -1;
}

ProgressFacts find_progress_facts(const core::Task& task, const TaskBounds& bounds,
                                  const std::vector<AtomGroup>& groups, core::NumVarId accumulator) {
  ++analysis_counts().progress_facts;
  ProgressFacts f;
  f.accumulator = accumulator;
  f.mode_group = find_mode_group(task, groups, accumulator);
  const AtomGroup* modes = f.mode_group >= 0 ? &groups[static_cast<std::size_t>(f.mode_group)] : nullptr;
  f.goal_atoms = required_atoms(task.goal);
  f.achievers.resize(f.goal_atoms.size());
  for (std::size_t g = 0; g < f.goal_atoms.size(); ++g) f.achievers[g] = sole_action_achievers(task, f.goal_atoms[g]);
  f.clock_bound = clock_bounds(task, f, bounds.clock_rate);
  const std::vector<bool> discrete = discretely_changed(task);
  const std::vector<bool> continuous = continuously_changed(task);
  for (std::size_t xi = 0; xi < task.numvar_names.size(); ++xi) {
    if (discrete[xi] || !continuous[xi] || !std::isnan(bounds.clock_rate[xi])) continue;
    if (static_cast<std::int32_t>(xi) == accumulator.value()) continue;
    ProgressFluent c = needs_of(task, f, core::NumVarId(static_cast<std::int32_t>(xi)));
    if (c.needs.empty()) continue;
    structure_of(task, f, bounds, modes, c);
    f.fluents.push_back(std::move(c));
  }
  return f;
}

}  // namespace pddl::planner
