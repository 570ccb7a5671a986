#include "planner/analysis/mutex_groups.h"

#include "planner/analysis/analysis_counts.h"

#include <algorithm>
#include <numeric>

namespace pddl::planner {

namespace {

using core::AtomId;
using core::Condition;
using core::EffectSet;

// One discrete change: the condition it requires and what it does.
struct Change {
  const Condition* pre;
  const EffectSet* effect;
};

std::vector<Change> all_changes(const core::Task& task) {
  std::vector<Change> out;
  for (const auto& a : task.actions)
    for (const auto& e : a.effects) out.push_back({&a.precondition, &e});
  for (const auto& ev : task.events)
    for (const auto& e : ev.effects) out.push_back({&ev.precondition, &e});
  for (const auto& d : task.durative_actions) {
    for (const auto& e : d.start_effects) out.push_back({&d.at_start, &e});
    for (const auto& e : d.end_effects) out.push_back({&d.at_end, &e});
  }
  return out;
}


// Union-find over atom indices.
struct Components {
  std::vector<std::size_t> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

bool proves(const core::Task& task, const std::vector<Change>& changes, const AtomGroup& g) {
  std::size_t initially = 0;
  for (AtomId a : g) {
    if (task.atom_is_derived[a.index()]) return false;
    if (task.initial_atoms[a.index()]) ++initially;
  }
  if (initially != 1) return false;
  for (const auto& te : task.timed_effects) {
    for (AtomId a : g) {
      if (contains(te.effect.adds, a) || contains(te.effect.dels, a)) return false;
    }
  }
  for (const Change& c : changes) {
    std::vector<AtomId> adds, dels, req;
    for (AtomId a : g) {
      if (contains(c.effect->adds, a)) adds.push_back(a);
      if (contains(c.effect->dels, a)) dels.push_back(a);
    }
    if (adds.empty() && dels.empty()) continue;
    if (c.effect->condition.kind != Condition::Kind::TRUE) return false;
    for (AtomId a : required_atoms(*c.pre)) {
      if (contains(g, a)) req.push_back(a);
    }
    if (adds.size() > 1) return false;
    if (adds.empty()) return false;  // deletes a member and adds none
    AtomId added = adds[0];
    if (contains(req, added) && !contains(dels, added)) continue;  // already true: no change
    bool swaps = std::any_of(req.begin(), req.end(),
                             [&](AtomId r) { return r != added && contains(dels, r); });
    if (!swaps) return false;
  }
  return true;
}

}  // namespace

std::vector<AtomId> required_atoms(const Condition& c) {
  std::vector<AtomId> out;
  if (c.kind == Condition::Kind::ATOM) out.push_back(c.atom);
  if (c.kind == Condition::Kind::AND) {
    for (const Condition& k : c.kids) {
      if (k.kind == Condition::Kind::ATOM) out.push_back(k.atom);
    }
  }
  return out;
}

std::vector<AtomGroup> find_exactly_one_groups(const core::Task& task) {
  ++analysis_counts().exactly_one_groups;
  std::vector<Change> changes = all_changes(task);
  // Candidates: atoms connected by "requires and deletes one, adds another".
  Components comp(task.atom_names.size());
  std::vector<bool> touched(task.atom_names.size(), false);
  for (const Change& c : changes) {
    for (AtomId r : required_atoms(*c.pre)) {
      if (!contains(c.effect->dels, r)) continue;
      for (AtomId a : c.effect->adds) {
        comp.join(r.index(), a.index());
        touched[r.index()] = touched[a.index()] = true;
      }
    }
  }
  std::vector<AtomGroup> by_root(task.atom_names.size());
  for (std::size_t a = 0; a < task.atom_names.size(); ++a) {
    if (touched[a]) by_root[comp.find(a)].push_back(AtomId(static_cast<std::int32_t>(a)));
  }
  std::vector<AtomGroup> groups;
  for (AtomGroup& g : by_root) {
    if (g.size() < 2) continue;
    if (proves(task, changes, g)) {
      groups.push_back(g);
      continue;
    }
    // The component may hold extra atoms (the rover's `arrived` is added
    // with `stopped`); try it without each member that is never deleted.
    AtomGroup trimmed;
    for (AtomId a : g) {
      bool deleted = std::any_of(changes.begin(), changes.end(),
                                 [&](const Change& c) { return contains(c.effect->dels, a); });
      if (deleted) trimmed.push_back(a);
    }
    if (trimmed.size() >= 2 && trimmed.size() < g.size() && proves(task, changes, trimmed)) {
      groups.push_back(trimmed);
    }
  }
  return groups;
}

namespace {

// Does some unconditional effect set of `effects` delete `atom`?
bool deletes(const std::vector<core::EffectSet>& effects, core::AtomId atom) {
  for (const core::EffectSet& e : effects) {
    if (e.condition.kind == core::Condition::Kind::TRUE && contains(e.dels, atom)) return true;
  }
  return false;
}

}  // namespace

OneShot find_one_shot(const core::Task& task) {
  std::vector<bool> added(task.atom_names.size(), false);
  auto mark = [&](const std::vector<core::EffectSet>& effects) {
    for (const core::EffectSet& e : effects)
      for (core::AtomId a : e.adds) added[a.index()] = true;
  };
  for (const auto& a : task.actions) mark(a.effects);
  for (const auto& e : task.events) mark(e.effects);
  for (const auto& d : task.durative_actions) {
    mark(d.start_effects);
    mark(d.end_effects);
  }
  for (const auto& te : task.timed_effects)
    for (core::AtomId a : te.effect.adds) added[a.index()] = true;
  for (const auto& ax : task.axioms) added[ax.head.index()] = true;
  auto consumes = [&](const core::Condition& pre, const std::vector<core::EffectSet>& effects) {
    for (core::AtomId a : required_atoms(pre))
      if (!added[a.index()] && deletes(effects, a)) return true;
    return false;
  };
  OneShot out;
  for (const auto& a : task.actions) out.actions.push_back(consumes(a.precondition, a.effects));
  for (const auto& e : task.events) out.events.push_back(consumes(e.precondition, e.effects));
  for (const auto& d : task.durative_actions) out.starts.push_back(consumes(d.at_start, d.start_effects));
  return out;
}

}  // namespace pddl::planner
