#include "planner/search/search_space.h"

#include <algorithm>

namespace pddl::planner {

SearchSpace::SearchSpace(const core::Task& task, const TaskFacts& facts, const SearchOptions& options)
    : facts_(facts),
      registry_(task, facts.roles, options.precision, facts.shift.enabled ? facts.shift.rate : std::vector<double>{},
                options.hash_compaction) {}

template <class Value>
bool SearchSpace::dominates(StateId stored, double g, double time, const Value& value) const {
  const NodeInfo& node = nodes_[stored.index()];
  if (node.g > g + 1e-12) return false;
  double kept_time = time;
  if (facts_.shift.enabled) {
    kept_time = node.time;
    if (kept_time > time + 1e-9) return false;
  }
  const std::vector<VarRole>& role = facts_.roles.role;
  for (std::size_t x = 0; x < role.size(); ++x) {
    if (role[x] != VarRole::HIGHER_BETTER && role[x] != VarRole::LOWER_BETTER) continue;
    const double kept = registry_.value(stored, core::NumVarId(static_cast<std::int32_t>(x)));
    const bool worse = role[x] == VarRole::HIGHER_BETTER ? kept < value(x) : kept > value(x);
    if (worse && !facts_.safe.safe(x, kept, kept_time)) return false;
  }
  return true;
}

bool SearchSpace::dominated(const core::State& s, double g) {
  registry_.pack(s);
  packed_ = &s;
  return dominated_packed(g);
}

bool SearchSpace::dominated_packed(double g) {
  const core::State& s = *packed_;
  for (StateId r = registry_.find_packed(); r.valid(); r = registry_.next_same_key(r)) {
    if (!nodes_[r.index()].dead && dominates(r, g, s.time, [&](std::size_t x) { return s.values[x]; })) return true;
  }
  return false;
}

StateId SearchSpace::add(const core::State& s, const NodeInfo& info) {
  (void)s;
  if (registry_.compact()) {
    full_[static_cast<std::int32_t>(registry_.size())] = {registry_.full_words(), registry_.full_key_words()};
  }
  const StateId id = registry_.insert_packed();
  nodes_.push_back(info);
  // States this one dominates will not be expanded (again).
  for (StateId r = registry_.next_same_key(id); r.valid(); r = registry_.next_same_key(r)) {
    NodeInfo& other = nodes_[r.index()];
    if (other.dead || other.g < info.g) continue;
    // Read straight from the record: only its time and dominance fluents count.
    auto stored = [&](std::size_t x) { return registry_.value(r, core::NumVarId(static_cast<std::int32_t>(x))); };
    if (dominates(id, other.g, other.time, stored)) other.dead = true;
  }
  return id;
}

void SearchSpace::state(StateId id, core::State& out) const {
  if (registry_.compact()) {
    const auto& [words, key_words] = full_.at(id.value());
    registry_.unpack_words(words, key_words, out);
  } else {
    registry_.unpack(id, out);
  }
}

void SearchSpace::release(StateId id) {
  if (registry_.compact()) full_.erase(id.value());
}

bool SearchSpace::close(StateId id, core::State& out, std::int64_t& stale) {
  NodeInfo& n = node(id);
  const bool live = !n.closed && !n.dead;
  if (live) {
    n.closed = true;
    state(id, out);
  } else {
    ++stale;
  }
  release(id);
  return live;
}

std::size_t SearchSpace::memory_bytes() const {
  return registry_.memory_bytes() + nodes_.capacity() * sizeof(NodeInfo);
}

void SearchSpace::extract(StateId goal, const core::State& goal_state, double metric, SearchResult& result) const {
  std::vector<NodeInfo> path;
  for (std::int32_t n = goal.value(); n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    path.push_back(nodes_[static_cast<std::size_t>(n)]);
  }
  std::reverse(path.begin(), path.end());
  plan_from_path(path, goal_state, metric, result);
}

std::uint64_t SearchSpace::key_hash(const core::State& s) {
  registry_.pack(s);
  packed_ = &s;
  return registry_.packed_hash();
}

void plan_from_path(const std::vector<NodeInfo>& path, const core::State& goal_state, double metric,
                    SearchResult& result) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const NodeInfo& node = path[i];
    if (node.label.kind != Label::Kind::SNAP) continue;
    const NodeInfo& pnode = path[i - 1];
    const bool first_at_instant = pnode.label.kind != Label::Kind::SNAP;
    result.plan.push_back({node.label.at, node.label.snap, first_at_instant && pnode.fired_now});
  }
  result.end_time = goal_state.time;
  result.cost = path.back().g;
  result.metric = metric;
}

}  // namespace pddl::planner
