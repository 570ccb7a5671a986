// [IncrementalClosure] for the time-relaxed reachability heuristic
// (time_relaxation.h): which fluents and atoms each operator of the closure
// reads, so that a closure round re-examines only the operators whose inputs
// changed since they were last examined.
//
// Examining an operator is a function of the boxes of the fluents it reads
// (its condition, its effects' conditions and values, its duration
// constraints), of the boxes of the fluents it writes, and of the flags of
// the atoms it reads or writes. Within an estimate these only grow (boxes
// are hulled, flags set), except where a rejected layer jump restores them
// or clocks move, and both show up as changes. So an operator none of whose
// inputs changed since it was last examined would change nothing now: it was
// impossible then and still is, or it applied then, and applying it again to
// the same inputs gives what it gave. Skipping it gives the same closure.
// Processes are indexed the same way: rates() re-evaluates the rates of a
// process only when its precondition or its rates read something that
// changed.
#include <algorithm>

#include "planner/heuristics/time_relaxation.h"

namespace pddl::planner {

namespace {

using core::Condition;

struct Reads {
  std::vector<std::uint32_t> vars, atoms;
  void expr(const core::NumExpr& e) {
    for (const core::Instr& in : e.code) {
      if (in.op == core::Op::VAR) vars.push_back(static_cast<std::uint32_t>(in.index));
    }
  }
  void cond(const Condition& c) {
    if (c.kind == Condition::Kind::ATOM || c.kind == Condition::Kind::NOT_ATOM) atoms.push_back(static_cast<std::uint32_t>(c.atom.index()));
    if (c.kind == Condition::Kind::COMPARE) {
      expr(c.comparison.lhs);
      expr(c.comparison.rhs);
    }
    for (const Condition& k : c.kids) cond(k);
  }
  void effects(const std::vector<core::EffectSet>& sets) {
    for (const auto& es : sets) {
      cond(es.condition);
      for (core::AtomId a : es.adds) atoms.push_back(static_cast<std::uint32_t>(a.index()));
      for (core::AtomId a : es.dels) atoms.push_back(static_cast<std::uint32_t>(a.index()));
      for (const auto& ne : es.numeric) {
        vars.push_back(static_cast<std::uint32_t>(ne.var.index()));
        expr(ne.value);
      }
    }
  }
};

void add_readers(std::vector<std::vector<std::uint32_t>>& by_var, std::vector<std::vector<std::uint32_t>>& by_atom,
                 Reads& r, std::uint32_t op) {
  for (auto* v : {&r.vars, &r.atoms}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  for (std::uint32_t x : r.vars) by_var[x].push_back(op);
  for (std::uint32_t a : r.atoms) by_atom[a].push_back(op);
}

}  // namespace

void TimeRelaxationHeuristic::index_readers() {
  readers_of_var_.assign(task_.numvar_names.size(), {});
  readers_of_atom_.assign(task_.atom_names.size(), {});
  std::uint32_t op = 0;
  for (const auto& a : task_.actions) {
    Reads r;
    r.cond(a.precondition);
    r.effects(a.effects);
    add_readers(readers_of_var_, readers_of_atom_, r, op++);
  }
  for (const auto& e : task_.events) {
    Reads r;
    r.cond(e.precondition);
    r.effects(e.effects);
    add_readers(readers_of_var_, readers_of_atom_, r, op++);
  }
  for (const auto& d : task_.durative_actions) {  // the start; ends are examined every round
    Reads r;
    r.cond(d.at_start);
    r.effects(d.start_effects);
    for (const auto& c : d.duration) r.expr(c.bound);
    add_readers(readers_of_var_, readers_of_atom_, r, op++);
  }
  first_process_op_ = op;
  proc_rate_begin_.clear();
  for (const auto& p : task_.processes) {  // rates() caches each process's contribution
    Reads r;
    r.cond(p.precondition);
    for (const auto& c : p.rates) r.expr(c.rate);
    add_readers(readers_of_var_, readers_of_atom_, r, op++);
    proc_rate_begin_.push_back(proc_rates_.size());
    proc_rates_.resize(proc_rates_.size() + p.rates.size());
  }
  proc_rate_begin_.push_back(proc_rates_.size());
  proc_on_.assign(task_.processes.size(), 0);
  dirty_.assign(op, 1);
}

void TimeRelaxationHeuristic::mark_all_dirty() {
  std::fill(dirty_.begin(), dirty_.end(), 1);
  seen_box_ = box_;
  seen_true_ = can_true_;
  seen_false_ = can_false_;
}

void TimeRelaxationHeuristic::mark_changes() {
  if (seen_box_.size() != box_.size() || seen_true_.size() != can_true_.size()) {
    mark_all_dirty();
    return;
  }
  for (std::size_t x = 0; x < box_.size(); ++x) {
    if (box_[x] == seen_box_[x]) continue;
    seen_box_[x] = box_[x];
    for (std::uint32_t op : readers_of_var_[x]) dirty_[op] = 1;
  }
  for (std::size_t a = 0; a < can_true_.size(); ++a) {
    if (can_true_[a] == seen_true_[a] && can_false_[a] == seen_false_[a]) continue;
    seen_true_[a] = can_true_[a];
    seen_false_[a] = can_false_[a];
    for (std::uint32_t op : readers_of_atom_[a]) dirty_[op] = 1;
  }
}

}  // namespace pddl::planner
