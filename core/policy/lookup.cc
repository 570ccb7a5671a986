#include "core/policy/lookup.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace pddl::core::policy {

namespace {

// A border is worth trying when the state is at least this far (in cells)
// from its cell's centre.
constexpr double kBorderZone = 0.25;
// At most this many fluents are flipped across their borders together.
constexpr std::size_t kMaxFlips = 6;

// The task's index of the operator a label names (PolicyError if none).
std::int32_t operator_index(const Task& task, const DecisionLabel& l) {
  if (l.kind == Snap::Kind::ACTION) {
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
      if (task.actions[a].name == l.name) return static_cast<std::int32_t>(a);
    }
    throw PolicyError("the table's decision '" + l.name + "' is no action of the task");
  }
  for (std::size_t d = 0; d < task.durative_actions.size(); ++d) {
    if (task.durative_actions[d].name == l.name) return static_cast<std::int32_t>(d);
  }
  throw PolicyError("the table's decision '" + to_string(l) + "' is no durative action of the task");
}

}  // namespace

PolicyLookup::PolicyLookup(const PolicyTable& table, const Task& task) : table_(table), task_(task) {
  table.check_task(task);
  for (const DecisionLabel& l : table.labels) {
    snaps_.push_back(l.wait ? Snap{} : l.snap(operator_index(task, l)));
  }
}

std::string PolicyLookup::decision_name(std::uint32_t decision) const {
  if (decision == kDecisionGoal) return "goal reached (stop)";
  if (decision == kDecisionNone) return "none (no goal is reachable)";
  return to_string(table_.labels.at(decision));
}

// Tries the cells across the borders the state is near, fewest flips first.
std::optional<TableEntry> PolicyLookup::find_near(Fields& key, const std::vector<double>& offsets,
                                                   LookupResult& r) const {
  const GridSpec& spec = table_.spec;
  std::vector<std::size_t> near;  // key fluents near a border
  for (std::size_t i = 0; i < offsets.size() && near.size() < kMaxFlips; ++i) {
    if (std::fabs(offsets[i]) >= kBorderZone * spec.fluents[i].precision) near.push_back(i);
  }
  const std::size_t combos = std::size_t{1} << near.size();
  for (std::size_t flips = 1; flips <= near.size(); ++flips) {
    for (std::size_t mask = 1; mask < combos; ++mask) {
      if (static_cast<std::size_t>(__builtin_popcountll(mask)) != flips) continue;
      Fields k = key;
      for (std::size_t b = 0; b < near.size(); ++b) {
        if (!((mask >> b) & 1)) continue;
        const std::size_t f = spec.fluent_field() + 2 * near[b] + 1;
        k[f] += offsets[near[b]] > 0 ? 1 : -1;
      }
      if (auto e = table_.find(k)) {
        key = k;
        r.neighbour = true;
        return e;
      }
    }
  }
  return std::nullopt;
}

LookupResult PolicyLookup::look_up(const State& state, bool goal_reached, bool loose_fired) const {
  const GridSpec& spec = table_.spec;
  LookupResult r;
  const double ticks = state.time / spec.dt;
  if (std::fabs(ticks - std::round(ticks)) > 1e-6) {
    r.status = LookupStatus::NOT_KEYABLE;
    r.note = "t=" + std::to_string(state.time) + " is not a decision instant (a multiple of dt)";
    return r;
  }
  if (state.time > spec.deadline + 1e-9) {
    r.status = LookupStatus::PAST_DEADLINE;
    r.note = "past the goal deadline t=" + std::to_string(spec.deadline) + ": no goal is reachable";
    return r;
  }
  if (const int c = clock_mismatch(spec, state); c >= 0) {
    r.status = LookupStatus::NOT_KEYABLE;
    r.note = "clock '" + spec.clocks[static_cast<std::size_t>(c)].name + "' disagrees with the time";
    return r;
  }
  if (const int b = dead_bound_violated(spec, state); b >= 0) {
    // Answered by the header: the table does not hold such states.
    r.status = LookupStatus::FOUND;
    r.entry = TableEntry{std::numeric_limits<double>::infinity(), kDecisionNone};
    r.by_rule = true;
    r.note = describe_dead_bound(spec, b, state);
    return r;
  }
  if (!key_of(spec, state, goal_reached, r.key)) {
    r.status = LookupStatus::NOT_KEYABLE;
    r.note = "more durative actions running than the table has slots for";
    return r;
  }
  r.offsets = cell_offsets(spec, state);
  for (std::size_t i = 0; i < r.offsets.size(); ++i) {
    r.max_offset_cells = std::max(r.max_offset_cells, std::fabs(r.offsets[i]) / spec.fluents[i].precision);
  }
  std::optional<TableEntry> e = table_.find(r.key);
  if (!e) e = find_near(r.key, r.offsets, r);
  if (!e && loose_fired) {
    const std::vector<Fields> near = table_.near_keys(r.key, spec.fired_field(), 2);
    if (near.size() == 1) {
      r.key = near[0];
      r.fired_differs = true;
      e = table_.find(r.key);
    }
  }
  if (!e) return r;
  r.status = LookupStatus::FOUND;
  r.entry = *e;
  if (r.neighbour) r.note = "not in its own cell: found in the neighbouring cell across a border";
  if (r.fired_differs) {
    r.note += std::string(r.note.empty() ? "" : "; ") + "the events fired at this instant were taken from the table's only match";
  }
  return r;
}

std::string describe(const PolicyLookup& lookup, const LookupResult& r) {
  const PolicyTable& t = lookup.table();
  std::ostringstream o;
  o.precision(12);
  switch (r.status) {
    case LookupStatus::FOUND:
      o << "decision: " << lookup.decision_name(r.entry.decision) << "\n";
      o << "cost to go: ";
      if (std::isfinite(r.entry.cost)) o << r.entry.cost; else o << "none (no goal is reachable)";
      o << "\n";
      if (r.by_rule) o << "by the table's header: " << r.note << "\n";
      break;
    case LookupStatus::OUTSIDE: o << "outside the table: no explored state lies in this cell\n"; break;
    case LookupStatus::PAST_DEADLINE: o << "outside the table: " << r.note << "\n"; break;
    case LookupStatus::NOT_KEYABLE: o << "cannot look up: " << r.note << "\n"; break;
  }
  if (r.key.empty()) return o.str();
  o << "cell: " << describe_key(t.spec, r.key) << "\n";
  bool off = false;
  for (std::size_t i = 0; i < r.offsets.size(); ++i) {
    if (r.offsets[i] == 0.0) continue;
    if (!off) o << "snapped to the grid:";
    off = true;
    o << " " << t.spec.fluents[i].name << " " << (r.offsets[i] > 0 ? "+" : "") << r.offsets[i];
  }
  if (off) o << " (largest " << r.max_offset_cells << " of a cell)\n";
  if (!r.note.empty() && r.status == LookupStatus::FOUND) o << "note: " << r.note << "\n";
  return o.str();
}

}  // namespace pddl::core::policy
