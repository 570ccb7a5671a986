#include "planner/universal/samples.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/policy/policy_table.h"
#include "core/policy/state_json.h"

namespace pddl::planner::universal {

namespace {

using core::policy::Fields;
using core::policy::FluentStatus;
using nlohmann::json;

struct Ranged {
  std::size_t fluent;  // index into spec.fluents
  double lo, hi, step;
};

// The ranges by key fluent (a range over a fluent the key does not hold is
// an error: it could not pick states, and would not keep them in their cells).
std::vector<Ranged> ranged_fluents(const core::Task& task, const core::policy::GridSpec& spec, const std::string& text) {
  std::vector<Ranged> out;
  for (const core::policy::PerturbRange& r : core::policy::parse_ranges(task, text)) {
    for (core::NumVarId x : r.vars) {
      std::size_t i = 0;
      while (i < spec.fluents.size() && spec.fluents[i].var != x) ++i;
      if (i == spec.fluents.size()) {
        throw core::policy::PolicyError("--sample-range: '" + task.numvar_names[x.index()] + "' is not a key fluent");
      }
      out.push_back({i, r.lo, r.hi, r.step});
    }
  }
  return out;
}

// Is `k` a candidate around the nominal key `n`?
bool candidate(const core::policy::GridSpec& spec, const std::vector<Ranged>& ranged, const Fields& n,
               const Fields& k) {
  if (!std::equal(k.begin(), k.begin() + static_cast<std::ptrdiff_t>(spec.fluent_field()), n.begin())) return false;
  if (!std::equal(k.begin() + static_cast<std::ptrdiff_t>(spec.fired_field()), k.end(),
                  n.begin() + static_cast<std::ptrdiff_t>(spec.fired_field()))) {
    return false;
  }
  for (std::size_t i = 0; i < spec.fluents.size(); ++i) {
    if (k[spec.fluent_field() + 2 * i] != n[spec.fluent_field() + 2 * i]) return false;
  }
  for (const Ranged& r : ranged) {
    const std::size_t f = spec.fluent_field() + 2 * r.fluent;
    if (k[f] != static_cast<std::int64_t>(FluentStatus::VALUE)) continue;
    const double d = static_cast<double>(k[f + 1] - n[f + 1]) * spec.fluents[r.fluent].precision;
    const double slack = 0.5 * spec.fluents[r.fluent].precision;
    if (d < r.lo - slack || d > r.hi + slack) return false;
  }
  return true;
}

// The first state of the nominal run at each of its decision instants.
std::map<std::int64_t, std::uint32_t> nominal_run(const ExploredGraph& g, const CostToGo& j) {
  std::vector<std::uint32_t> states;
  follow_decisions(g, j, g.roots[0], &states);
  std::map<std::int64_t, std::uint32_t> at;
  Fields key;
  for (std::uint32_t s : states) {
    g.keys.key(s, key);
    at.emplace(key[0], s);
  }
  return at;
}

std::vector<std::uint32_t> candidates_at(const ExploredGraph& g, const std::vector<Ranged>& ranged, std::int64_t tick,
                                         std::uint32_t nominal) {
  Fields n, k;
  g.keys.key(nominal, n);
  std::vector<std::uint32_t> out;
  for (std::size_t b = 0; b + 1 < g.tick_begin.size(); ++b) {
    if (g.tick_of[b] != tick) continue;
    for (std::size_t i = g.tick_begin[b]; i < g.tick_begin[b + 1]; ++i) {
      g.keys.key(g.order[i], k);
      if (candidate(g.spec, ranged, n, k)) out.push_back(g.order[i]);
    }
  }
  return out;
}

// Changes the safe ranged fluents by drawn amounts, where that keeps the key.
void perturb_safe(const ExploredGraph& g, const std::vector<Ranged>& ranged, std::uint64_t seed, std::size_t i,
                  core::State& s) {
  Fields before, after;
  core::policy::key_of(g.spec, s, false, before);
  for (std::size_t r = 0; r < ranged.size(); ++r) {
    const std::size_t f = g.spec.fluent_field() + 2 * ranged[r].fluent;
    if (before[f] != static_cast<std::int64_t>(FluentStatus::SAFE)) continue;
    core::policy::PerturbRange range{{g.spec.fluents[ranged[r].fluent].var}, "", ranged[r].lo, ranged[r].hi, ranged[r].step};
    const auto p = core::policy::random_perturbation({range}, seed, i * 64 + r + 2);
    core::State t = s;
    core::policy::apply_perturbation(p, t);
    core::policy::key_of(g.spec, t, false, after);
    if (after == before) s = t;
  }
}

}  // namespace

std::size_t write_samples(const core::Task& task, core::Simulator& sim, const ExploredGraph& g, const CostToGo& j,
                          const SampleOptions& opt, double horizon, std::ostream& err) {
  const std::vector<Ranged> ranged = ranged_fluents(task, g.spec, opt.ranges);
  const std::map<std::int64_t, std::uint32_t> nominal = nominal_run(g, j);
  if (nominal.empty()) throw core::policy::PolicyError("--universal-samples: the initial state has no plan to perturb");
  std::map<std::int64_t, std::vector<std::uint32_t>> cands;
  std::ofstream out(opt.out);
  std::size_t written = 0;
  for (std::size_t i = 0; i < opt.count; ++i) {
    auto it = nominal.begin();
    std::advance(it, static_cast<std::ptrdiff_t>(core::policy::seeded_uniform(opt.seed, i, 0) *
                                                 static_cast<double>(nominal.size())));
    auto [c, fresh] = cands.try_emplace(it->first);
    if (fresh) c->second = candidates_at(g, ranged, it->first, it->second);
    if (c->second.empty()) continue;
    const auto pick = static_cast<std::size_t>(core::policy::seeded_uniform(opt.seed, i, 1) *
                                               static_cast<double>(c->second.size()));
    const std::uint32_t id = c->second[std::min(pick, c->second.size() - 1)];
    core::State s = reconstruct(task, sim, g, id, horizon);
    perturb_safe(g, ranged, opt.seed, i, s);
    const core::State n = reconstruct(task, sim, g, it->second, horizon);
    json change = json::object();
    for (const Ranged& r : ranged) {
      const std::size_t x = g.spec.fluents[r.fluent].var.index();
      change[task.numvar_names[x]] = s.values[x] - n.values[x];
    }
    const double cost = j.cost[id];
    out << json{{"sample", i}, {"time", s.time}, {"candidates", c->second.size()}, {"perturbation", change},
                {"cost_to_go", std::isfinite(cost) ? json(cost) : json(nullptr)},
                {"state", core::policy::state_to_json(task, s)}}.dump()
        << '\n';
    ++written;
  }
  if (!out) err << "planner: cannot write " << opt.out << '\n';
  return written;
}

}  // namespace pddl::planner::universal
