#include "core/policy/state_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/policy/policy_table.h"

namespace pddl::core::policy {

namespace {

using nlohmann::json;

template <class Names>
std::int32_t index_of(const Names& names, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<std::int32_t>(i);
  }
  throw PolicyError(std::string("no ") + what + " named '" + name + "'");
}

std::vector<std::string> event_names(const Task& task) {
  std::vector<std::string> n;
  for (const Event& e : task.events) n.push_back(e.name);
  return n;
}

std::vector<std::string> durative_names(const Task& task) {
  std::vector<std::string> n;
  for (const DurativeAction& d : task.durative_actions) n.push_back(d.name);
  return n;
}

// "d+s" -> the fluents' ids.
std::vector<NumVarId> fluents_named(const Task& task, const std::string& names) {
  std::vector<NumVarId> vars;
  std::size_t from = 0;
  while (from <= names.size()) {
    const std::size_t plus = std::min(names.find('+', from), names.size());
    vars.emplace_back(index_of(task.numvar_names, names.substr(from, plus - from), "fluent"));
    from = plus + 1;
  }
  return vars;
}

double number(const std::string& text, const std::string& item) {
  double v = 0.0;
  const char* first = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
    throw PolicyError("'" + item + "': '" + text + "' is not a number");
  }
  return v;
}

// "a=1,b=2" -> {"a", "1"}, {"b", "2"}.
std::vector<std::pair<std::string, std::string>> items(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> parts;
  for (std::size_t from = 0;;) {
    const std::size_t comma = text.find(',', from);
    parts.push_back(text.substr(from, comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  for (const std::string& item : parts) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw PolicyError("'" + item + "': expected FLUENT=VALUE");
    }
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  if (out.empty()) throw PolicyError("an empty perturbation");
  return out;
}

}  // namespace

State state_from_json(const Task& task, const json& j, const State& base) {
  if (!j.is_object()) throw PolicyError("a state must be a JSON object");
  State s = base;
  try {
    if (j.contains("time")) s.time = j.at("time").get<double>();
    if (j.contains("atoms")) {
      for (std::size_t a = 0; a < s.atoms.size(); ++a) {
        if (!task.atom_is_derived[a]) s.atoms[a] = false;
      }
      for (const json& a : j.at("atoms")) s.atoms[index_of(task.atom_names, a.get<std::string>(), "atom")] = true;
    }
    if (j.contains("fluents")) {
      for (const auto& [name, v] : j.at("fluents").items()) {
        s.values[static_cast<std::size_t>(index_of(task.numvar_names, name, "fluent"))] =
            v.is_null() ? std::nan("") : v.get<double>();
      }
    }
    if (j.contains("fired")) {
      s.fired_now.clear();
      for (const json& e : j.at("fired")) s.fired_now.emplace_back(index_of(event_names(task), e.get<std::string>(), "event"));
    }
    if (j.contains("running")) {
      s.running.clear();
      for (const json& r : j.at("running")) {
        RunningAction a;
        a.action = DurativeId(index_of(durative_names(task), r.at("action").get<std::string>(), "durative action"));
        a.start = r.at("start").get<double>();
        // JSON has no infinity: an open instance with no longest duration is null.
        a.duration = r.at("duration").is_null() ? std::numeric_limits<double>::infinity() : r.at("duration").get<double>();
        a.open = r.value("open", false);
        a.min_duration = r.value("min_duration", 0.0);
        a.min_open = r.value("min_open", false);
        a.max_open = r.value("max_open", false);
        s.running.push_back(a);
      }
    }
    if (j.contains("timed_applied")) s.next_timed_effect = j.at("timed_applied").get<std::uint32_t>();
  } catch (const json::exception& e) {
    throw PolicyError(std::string("bad state: ") + e.what());
  }
  return s;
}

json state_to_json(const Task& task, const State& s) {
  json atoms = json::array(), fired = json::array(), running = json::array();
  for (std::size_t a = 0; a < s.atoms.size(); ++a) {
    if (s.atoms[a] && !task.atom_is_derived[a]) atoms.push_back(task.atom_names[a]);
  }
  json fluents = json::object();
  for (std::size_t x = 0; x < s.values.size(); ++x) {
    fluents[task.numvar_names[x]] = std::isnan(s.values[x]) ? json(nullptr) : json(s.values[x]);
  }
  for (EventId e : s.fired_now) fired.push_back(task.events[e.index()].name);
  for (const RunningAction& r : s.running) {
    json jr = {{"action", task.durative_actions[r.action.index()].name}, {"start", r.start},
               {"duration", std::isfinite(r.duration) ? json(r.duration) : json(nullptr)}};
    if (r.open) {
      jr["open"] = true;
      jr["min_duration"] = r.min_duration;
      jr["min_open"] = r.min_open;
      jr["max_open"] = r.max_open;
    }
    running.push_back(jr);
  }
  return {{"time", s.time}, {"atoms", atoms}, {"fluents", fluents}, {"fired", fired}, {"running", running},
          {"timed_applied", s.next_timed_effect}};
}

std::vector<Perturbation> parse_perturbation(const Task& task, const std::string& text) {
  std::vector<Perturbation> out;
  for (const auto& [names, value] : items(text)) {
    Perturbation p;
    p.vars = fluents_named(task, names);
    p.names = names;
    p.relative = value[0] == '+' || value[0] == '-';
    p.value = number(value, names + "=" + value);
    out.push_back(p);
  }
  return out;
}

std::vector<PerturbRange> parse_ranges(const Task& task, const std::string& text) {
  std::vector<PerturbRange> out;
  for (const auto& [names, value] : items(text)) {
    PerturbRange r;
    r.vars = fluents_named(task, names);
    r.names = names;
    std::vector<std::string> parts;
    std::stringstream in(value);
    for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
    const std::string item = names + "=" + value;
    if (parts.size() < 2 || parts.size() > 3) throw PolicyError("'" + item + "': expected FLUENT=LO:HI[:STEP]");
    r.lo = number(parts[0], item);
    r.hi = number(parts[1], item);
    if (parts.size() == 3) r.step = number(parts[2], item);
    if (r.hi < r.lo || r.step < 0.0) throw PolicyError("'" + item + "': needs LO <= HI and STEP >= 0");
    out.push_back(r);
  }
  return out;
}

// splitmix64 (Steele, Lea, Flood 2014): small, fast, and the same everywhere,
// unlike the standard library's distributions.
double seeded_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ULL + index * 0xbf58476d1ce4e5b9ULL + stream * 0x94d049bb133111ebULL;
  for (int round = 0; round < 2; ++round) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

std::vector<Perturbation> random_perturbation(const std::vector<PerturbRange>& ranges, std::uint64_t seed,
                                              std::uint64_t index) {
  std::vector<Perturbation> out;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const PerturbRange& r = ranges[i];
    const double u = seeded_uniform(seed, index, i + 1);
    double v = r.lo + u * (r.hi - r.lo);
    if (r.step > 0.0) {
      const auto n = static_cast<std::int64_t>(std::floor((r.hi - r.lo) / r.step + 1e-9)) + 1;
      v = r.lo + r.step * static_cast<double>(std::min<std::int64_t>(n - 1, static_cast<std::int64_t>(u * static_cast<double>(n))));
    }
    out.push_back({r.vars, r.names, true, v});
  }
  return out;
}

void apply_perturbation(const std::vector<Perturbation>& ps, State& state) {
  for (const Perturbation& p : ps) {
    for (NumVarId x : p.vars) {
      double& v = state.values[x.index()];
      v = p.relative ? v + p.value : p.value;
    }
  }
}

std::string to_string(const std::vector<Perturbation>& ps) {
  std::ostringstream o;
  o.precision(10);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    o << (i ? "," : "") << ps[i].names << "=" << (ps[i].relative && ps[i].value >= 0 ? "+" : "") << ps[i].value;
  }
  return o.str();
}

}  // namespace pddl::core::policy
