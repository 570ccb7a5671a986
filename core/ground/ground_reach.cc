#include "core/ground/ground_reach.h"

#include <algorithm>

namespace pddl::core::grounding {

namespace {

bool relaxed_holds(const Condition& c, const std::vector<bool>& reached) {
  switch (c.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return reached[c.atom.index()];
    case Condition::Kind::NOT_ATOM: return true;  // deletes are ignored
    case Condition::Kind::COMPARE: return true;   // numeric: assumed satisfiable
    case Condition::Kind::AND:
      return std::all_of(c.kids.begin(), c.kids.end(),
                         [&](const Condition& k) { return relaxed_holds(k, reached); });
    case Condition::Kind::OR:
      return std::any_of(c.kids.begin(), c.kids.end(),
                         [&](const Condition& k) { return relaxed_holds(k, reached); });
  }
  return true;
}

// Applies the relaxed effects of `sets`; true if something new was reached.
bool fire(const std::vector<EffectSet>& sets, std::vector<bool>& reached) {
  bool changed = false;
  for (const EffectSet& s : sets) {
    if (!relaxed_holds(s.condition, reached)) continue;
    for (AtomId a : s.adds) {
      if (!reached[a.index()]) {
        reached[a.index()] = true;
        changed = true;
      }
    }
  }
  return changed;
}

Condition simplify(const Condition& c, const std::vector<bool>& reached) {
  switch (c.kind) {
    case Condition::Kind::ATOM:
      return reached[c.atom.index()] ? c : make_false();
    case Condition::Kind::NOT_ATOM:
      return reached[c.atom.index()] ? c : make_true();
    case Condition::Kind::AND:
    case Condition::Kind::OR: {
      std::vector<Condition> kids;
      for (const Condition& k : c.kids) kids.push_back(simplify(k, reached));
      return c.kind == Condition::Kind::AND ? make_and(std::move(kids)) : make_or(std::move(kids));
    }
    default: return c;
  }
}

bool is_false(const Condition& c) { return c.kind == Condition::Kind::FALSE; }

void simplify_effects(std::vector<EffectSet>& sets, const std::vector<bool>& reached) {
  for (EffectSet& s : sets) {
    s.condition = simplify(s.condition, reached);
    // Deleting an atom that is never true changes nothing.
    std::erase_if(s.dels, [&](AtomId a) { return !reached[a.index()]; });
  }
  std::erase_if(sets, [](const EffectSet& s) {
    return is_false(s.condition) || (s.adds.empty() && s.dels.empty() && s.numeric.empty());
  });
}

void visit_condition(Condition& c, const std::function<void(AtomId&)>& atom,
                     const std::function<void(NumVarId&)>& var);

void visit_expr(NumExpr& e, const std::function<void(NumVarId&)>& var) {
  for (Instr& in : e.code) {
    if (in.op != Op::VAR) continue;
    NumVarId id(in.index);
    var(id);
    in.index = id.value();
  }
}

void visit_condition(Condition& c, const std::function<void(AtomId&)>& atom,
                     const std::function<void(NumVarId&)>& var) {
  if (c.kind == Condition::Kind::ATOM || c.kind == Condition::Kind::NOT_ATOM) atom(c.atom);
  if (c.kind == Condition::Kind::COMPARE) {
    visit_expr(c.comparison.lhs, var);
    visit_expr(c.comparison.rhs, var);
  }
  for (Condition& k : c.kids) visit_condition(k, atom, var);
}

void visit_effects(std::vector<EffectSet>& sets, const std::function<void(AtomId&)>& atom,
                   const std::function<void(NumVarId&)>& var) {
  for (EffectSet& s : sets) {
    visit_condition(s.condition, atom, var);
    for (AtomId& a : s.adds) atom(a);
    for (AtomId& a : s.dels) atom(a);
    for (NumericEffect& n : s.numeric) {
      var(n.var);
      visit_expr(n.value, var);
    }
  }
}

void visit_rates(std::vector<ContinuousEffect>& rates, const std::function<void(NumVarId&)>& var) {
  for (ContinuousEffect& r : rates) {
    var(r.var);
    visit_expr(r.rate, var);
  }
}

}  // namespace

std::vector<bool> relaxed_reachable(const Task& task, std::vector<bool> reached) {
  for (const TimedEffect& t : task.timed_effects) fire({t.effect}, reached);
  bool changed = true;
  while (changed) {
    changed = false;
    for (const Action& a : task.actions) {
      if (relaxed_holds(a.precondition, reached)) changed |= fire(a.effects, reached);
    }
    for (const Event& e : task.events) {
      if (relaxed_holds(e.precondition, reached)) changed |= fire(e.effects, reached);
    }
    for (const DurativeAction& d : task.durative_actions) {
      if (!relaxed_holds(d.at_start, reached) || !relaxed_holds(d.over_all, reached)) continue;
      changed |= fire(d.start_effects, reached);
      if (relaxed_holds(d.at_end, reached)) changed |= fire(d.end_effects, reached);
    }
    for (const Axiom& x : task.axioms) {
      if (!reached[x.head.index()] && relaxed_holds(x.body, reached)) {
        reached[x.head.index()] = true;
        changed = true;
      }
    }
  }
  return reached;
}

std::size_t prune_unreachable(Task& task, const std::vector<bool>& reached) {
  std::size_t before = task.actions.size() + task.events.size() + task.processes.size() +
                       task.durative_actions.size();
  for (Action& a : task.actions) {
    a.precondition = simplify(a.precondition, reached);
    simplify_effects(a.effects, reached);
  }
  std::erase_if(task.actions, [](const Action& a) { return is_false(a.precondition); });
  for (Event& e : task.events) {
    e.precondition = simplify(e.precondition, reached);
    simplify_effects(e.effects, reached);
  }
  std::erase_if(task.events, [](const Event& e) { return is_false(e.precondition); });
  for (Process& p : task.processes) p.precondition = simplify(p.precondition, reached);
  std::erase_if(task.processes, [](const Process& p) { return is_false(p.precondition); });
  for (DurativeAction& d : task.durative_actions) {
    d.at_start = simplify(d.at_start, reached);
    d.over_all = simplify(d.over_all, reached);
    d.at_end = simplify(d.at_end, reached);
    simplify_effects(d.start_effects, reached);
    simplify_effects(d.end_effects, reached);
  }
  std::erase_if(task.durative_actions, [](const DurativeAction& d) {
    return is_false(d.at_start) || is_false(d.over_all) || is_false(d.at_end);
  });
  for (Axiom& x : task.axioms) x.body = simplify(x.body, reached);
  std::erase_if(task.axioms, [&](const Axiom& x) {
    return is_false(x.body) || !reached[x.head.index()];
  });
  // Constraints that always hold go; their names go with them.
  std::vector<std::string>& names = task.global_constraint_names;
  names.resize(task.global_constraints.size());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < task.global_constraints.size(); ++i) {
    Condition g = simplify(task.global_constraints[i], reached);
    if (g.kind == Condition::Kind::TRUE) continue;
    task.global_constraints[kept] = std::move(g);
    names[kept] = names[i];
    ++kept;
  }
  task.global_constraints.resize(kept);
  names.resize(kept);
  task.goal = simplify(task.goal, reached);
  std::size_t after = task.actions.size() + task.events.size() + task.processes.size() +
                      task.durative_actions.size();
  return before - after;
}

void visit_ids(Task& task, const std::function<void(AtomId&)>& atom,
               const std::function<void(NumVarId&)>& var) {
  for (Action& a : task.actions) {
    visit_condition(a.precondition, atom, var);
    visit_effects(a.effects, atom, var);
  }
  for (Event& e : task.events) {
    visit_condition(e.precondition, atom, var);
    visit_effects(e.effects, atom, var);
  }
  for (Process& p : task.processes) {
    visit_condition(p.precondition, atom, var);
    visit_rates(p.rates, var);
  }
  for (DurativeAction& d : task.durative_actions) {
    for (DurationConstraint& c : d.duration) visit_expr(c.bound, var);
    visit_condition(d.at_start, atom, var);
    visit_condition(d.over_all, atom, var);
    visit_condition(d.at_end, atom, var);
    visit_effects(d.start_effects, atom, var);
    visit_effects(d.end_effects, atom, var);
    visit_rates(d.continuous, var);
  }
  for (Axiom& x : task.axioms) {
    atom(x.head);
    visit_condition(x.body, atom, var);
  }
  for (TimedEffect& t : task.timed_effects) {
    std::vector<EffectSet> one = {t.effect};
    visit_effects(one, atom, var);
    t.effect = std::move(one[0]);
  }
  for (Condition& g : task.global_constraints) visit_condition(g, atom, var);
  visit_condition(task.goal, atom, var);
  if (task.metric) visit_expr(task.metric->expr, var);
}

}  // namespace pddl::core::grounding
