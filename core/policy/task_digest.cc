// task_digest (policy_table.h): a table used with a task it was not built
// for would give wrong decisions without any visible error, so the table
// records a digest of everything that decides the transition system.
#include <cstring>
#include <string>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "core/policy/policy_table.h"

namespace pddl::core::policy {

namespace {

class Digest {
 public:
  Digest() : state_(XXH3_createState()) { XXH3_64bits_reset(state_); }
  ~Digest() { XXH3_freeState(state_); }
  Digest(const Digest&) = delete;
  Digest& operator=(const Digest&) = delete;

  void bytes(const void* p, std::size_t n) { XXH3_64bits_update(state_, p, n); }
  template <class T>
  void pod(T v) { bytes(&v, sizeof v); }
  void text(const std::string& s) {
    pod(s.size());
    bytes(s.data(), s.size());
  }
  void expr(const NumExpr& e) {
    pod(e.code.size());
    for (const Instr& i : e.code) {
      pod(static_cast<int>(i.op));
      pod(i.arity);
      pod(i.index);
      pod(i.value);
    }
  }
  void condition(const Condition& c) {
    pod(static_cast<int>(c.kind));
    pod(c.atom.value());
    if (c.kind == Condition::Kind::COMPARE) {
      expr(c.comparison.lhs);
      pod(static_cast<int>(c.comparison.op));
      expr(c.comparison.rhs);
    }
    pod(c.kids.size());
    for (const Condition& k : c.kids) condition(k);
  }
  void effects(const std::vector<EffectSet>& sets) {
    pod(sets.size());
    for (const EffectSet& e : sets) {
      condition(e.condition);
      for (AtomId a : e.adds) pod(a.value());
      pod(-1);
      for (AtomId a : e.dels) pod(a.value());
      pod(-2);
      for (const NumericEffect& n : e.numeric) {
        pod(n.var.value());
        pod(static_cast<int>(n.op));
        expr(n.value);
      }
    }
  }
  void rates(const std::vector<ContinuousEffect>& rs) {
    pod(rs.size());
    for (const ContinuousEffect& r : rs) {
      pod(r.var.value());
      expr(r.rate);
    }
  }
  std::uint64_t value() const { return XXH3_64bits_digest(state_); }

 private:
  XXH3_state_t* state_;
};

void operators(Digest& d, const Task& task) {
  for (const Action& a : task.actions) {
    d.text(a.name);
    d.condition(a.precondition);
    d.effects(a.effects);
  }
  for (const Event& e : task.events) {
    d.text(e.name);
    d.condition(e.precondition);
    d.effects(e.effects);
  }
  for (const Process& p : task.processes) {
    d.text(p.name);
    d.condition(p.precondition);
    d.rates(p.rates);
  }
  for (const DurativeAction& a : task.durative_actions) {
    d.text(a.name);
    for (const DurationConstraint& c : a.duration) {
      d.pod(static_cast<int>(c.op));
      d.expr(c.bound);
    }
    d.condition(a.at_start);
    d.condition(a.over_all);
    d.condition(a.at_end);
    d.effects(a.start_effects);
    d.effects(a.end_effects);
    d.rates(a.continuous);
  }
}

}  // namespace

std::uint64_t task_digest(const Task& task) {
  Digest d;
  d.text(task.domain_name);
  d.text(task.problem_name);
  for (const std::string& n : task.atom_names) d.text(n);
  for (const std::string& n : task.numvar_names) d.text(n);
  for (bool b : task.initial_atoms) d.pod(b);
  for (double v : task.initial_values) d.pod(v);
  operators(d, task);
  for (const Axiom& a : task.axioms) {
    d.pod(a.head.value());
    d.condition(a.body);
  }
  for (const TimedEffect& t : task.timed_effects) {
    d.pod(t.time);
    d.effects({t.effect});
  }
  for (const Condition& c : task.global_constraints) d.condition(c);
  d.condition(task.goal);
  d.pod(task.metric.has_value());
  if (task.metric) {
    d.pod(task.metric->minimize);
    d.expr(task.metric->expr);
  }
  for (const ExternalFunction& f : task.externals) d.text(f.name);
  return d.value();
}

}  // namespace pddl::core::policy
