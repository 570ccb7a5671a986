#include "core/policy/table_json.h"

#include <cmath>
#include <ostream>

namespace pddl::core::policy {

namespace {

using nlohmann::json;

const char* kind_name(Snap::Kind k) {
  switch (k) {
    case Snap::Kind::ACTION: return "action";
    case Snap::Kind::START: return "start";
    case Snap::Kind::END: return "end";
  }
  return "?";
}

json label_json(const DecisionLabel& l) {
  if (l.wait) return {{"kind", "wait"}};
  json j = {{"kind", kind_name(l.kind)}, {"name", l.name}, {"duration", l.duration}};
  if (l.open) j["open"] = true;
  return j;
}

DecisionLabel label_from_json(const json& j) {
  DecisionLabel l;
  const std::string kind = j.at("kind").get<std::string>();
  if (kind == "wait") return l;
  l.wait = false;
  if (kind == "action") {
    l.kind = Snap::Kind::ACTION;
  } else if (kind == "start") {
    l.kind = Snap::Kind::START;
  } else if (kind == "end") {
    l.kind = Snap::Kind::END;
  } else {
    throw PolicyError("unknown decision kind '" + kind + "'");
  }
  l.name = j.at("name").get<std::string>();
  l.duration = j.at("duration").get<double>();
  l.open = j.value("open", false);
  return l;
}

}  // namespace

json spec_json(const GridSpec& s) {
  json fluents = json::array();
  for (const FluentGrid& f : s.fluents) {
    json jf = {{"name", f.name}, {"var", f.var.value()}, {"precision", f.precision}};
    if (f.has_safe_level) {
      jf["safe_level"] = {{"higher_better", f.higher_better}, {"bound", f.safe_bound}, {"rate", f.safe_rate}};
    }
    fluents.push_back(jf);
  }
  json atoms = json::array();
  for (AtomId a : s.atoms) atoms.push_back(a.value());
  json clocks = json::array();
  for (const ClockFluent& c : s.clocks) {
    clocks.push_back({{"name", c.name}, {"var", c.var.value()}, {"initial", c.initial}, {"rate", c.rate}});
  }
  json bounds = json::array();
  for (const DeadBound& b : s.dead_bounds) {
    bounds.push_back({{"name", b.name}, {"var", b.var.value()}, {"upper", b.upper}, {"bound", b.bound}, {"rate", b.rate}});
  }
  return {{"dt", s.dt},
          {"deadline", s.deadline},
          {"goal_reading", s.goal_reading == GoalReading::ANY ? "any" : "at-happening"},
          {"atom_names", s.atom_names},
          {"atoms", atoms},
          {"event_names", s.event_names},
          {"durative_names", s.durative_names},
          {"running_slots", s.running_slots},
          {"duration_precision", s.duration_precision},
          {"fluents", fluents},
          {"clocks", clocks},
          {"dead_bounds", bounds}};
}

GridSpec spec_from_json(const json& j) {
  GridSpec s;
  s.dt = j.at("dt").get<double>();
  s.deadline = j.at("deadline").get<double>();
  s.goal_reading = j.at("goal_reading").get<std::string>() == "any" ? GoalReading::ANY : GoalReading::AT_HAPPENING;
  s.atom_names = j.at("atom_names").get<std::vector<std::string>>();
  for (int a : j.at("atoms").get<std::vector<int>>()) s.atoms.emplace_back(a);
  s.event_names = j.at("event_names").get<std::vector<std::string>>();
  s.durative_names = j.at("durative_names").get<std::vector<std::string>>();
  s.running_slots = j.at("running_slots").get<std::uint32_t>();
  s.duration_precision = j.at("duration_precision").get<double>();
  for (const json& jf : j.at("fluents")) {
    FluentGrid f;
    f.name = jf.at("name").get<std::string>();
    f.var = NumVarId(jf.at("var").get<int>());
    f.precision = jf.at("precision").get<double>();
    if (jf.contains("safe_level")) {
      const json& l = jf.at("safe_level");
      f.has_safe_level = true;
      f.higher_better = l.at("higher_better").get<bool>();
      f.safe_bound = l.at("bound").get<double>();
      f.safe_rate = l.at("rate").get<double>();
    }
    if (!(f.precision > 0.0) || !std::isfinite(f.precision)) throw PolicyError("fluent '" + f.name + "': bad precision");
    s.fluents.push_back(f);
  }
  for (const json& jc : j.at("clocks")) {
    s.clocks.push_back({jc.at("name").get<std::string>(), NumVarId(jc.at("var").get<int>()),
                        jc.at("initial").get<double>(), jc.at("rate").get<double>()});
  }
  for (const json& jb : j.at("dead_bounds")) {
    s.dead_bounds.push_back({jb.at("name").get<std::string>(), NumVarId(jb.at("var").get<int>()),
                             jb.at("upper").get<bool>(), jb.at("bound").get<double>(), jb.at("rate").get<double>()});
  }
  if (!(s.dt > 0.0) || s.atoms.size() != s.atom_names.size() || !(s.duration_precision > 0.0)) {
    throw PolicyError("inconsistent grid");
  }
  return s;
}

json header_json(const PolicyTable& t) {
  json labels = json::array();
  for (const DecisionLabel& l : t.labels) labels.push_back(label_json(l));
  std::vector<int> bits(t.packer().bits().begin(), t.packer().bits().end());
  return {{"format", "pddlplus universal plan"},
          {"version", t.version},
          {"domain", t.domain_name},
          {"problem", t.problem_name},
          {"task_digest", t.digest},
          {"grid", spec_json(t.spec)},
          {"labels", labels},
          {"key_layout", {{"base", t.packer().base()}, {"bits", bits}}},
          {"live_entries", t.live_count()},
          {"dead_entries", t.dead_count()},
          {"build", json::parse(t.build_json)}};
}

void from_header_json(const std::string& path, const std::string& text, PolicyTable& t, KeyPacker& packer,
                      std::uint64_t& live, std::uint64_t& dead) {
  try {
    const json j = json::parse(text);
    t.version = j.at("version").get<std::uint32_t>();
    if (t.version != kFormatVersion) {
      throw PolicyError("format version " + std::to_string(t.version) + ", this build reads version " +
                        std::to_string(kFormatVersion));
    }
    t.domain_name = j.at("domain").get<std::string>();
    t.problem_name = j.at("problem").get<std::string>();
    t.digest = j.at("task_digest").get<std::uint64_t>();
    t.spec = spec_from_json(j.at("grid"));
    for (const json& l : j.at("labels")) t.labels.push_back(label_from_json(l));
    const json& layout = j.at("key_layout");
    std::vector<std::uint8_t> bits;
    for (int b : layout.at("bits").get<std::vector<int>>()) bits.push_back(static_cast<std::uint8_t>(b));
    packer = KeyPacker(layout.at("base").get<std::vector<std::int64_t>>(), bits);
    if (packer.fields() != t.spec.field_count()) throw PolicyError("the key layout does not match the grid");
    live = j.at("live_entries").get<std::uint64_t>();
    dead = j.at("dead_entries").get<std::uint64_t>();
    t.build_json = j.at("build").dump();
  } catch (const PolicyError& e) {
    throw PolicyError(path + ": " + e.what());
  } catch (const std::exception& e) {
    throw PolicyError(path + ": bad table header: " + e.what());
  }
}

void check_spec_against(const GridSpec& spec, const Task& task) {
  for (std::size_t i = 0; i < spec.atoms.size(); ++i) {
    const AtomId a = spec.atoms[i];
    if (!a.valid() || a.index() >= task.atom_names.size() || task.atom_names[a.index()] != spec.atom_names[i]) {
      throw PolicyError("the table's atom '" + spec.atom_names[i] + "' is not the task's");
    }
  }
  for (const ClockFluent& c : spec.clocks) {
    if (!c.var.valid() || c.var.index() >= task.numvar_names.size() || task.numvar_names[c.var.index()] != c.name) {
      throw PolicyError("the table's clock '" + c.name + "' is not the task's");
    }
  }
  for (const DeadBound& b : spec.dead_bounds) {
    if (!b.var.valid() || b.var.index() >= task.numvar_names.size() || task.numvar_names[b.var.index()] != b.name) {
      throw PolicyError("the table's bound on '" + b.name + "' is not on the task's fluent");
    }
  }
  for (const FluentGrid& f : spec.fluents) {
    if (!f.var.valid() || f.var.index() >= task.numvar_names.size() || task.numvar_names[f.var.index()] != f.name) {
      throw PolicyError("the table's fluent '" + f.name + "' is not the task's");
    }
  }
  if (spec.event_names.size() != task.events.size()) throw PolicyError("the table's events are not the task's");
  for (std::size_t e = 0; e < task.events.size(); ++e) {
    if (task.events[e].name != spec.event_names[e]) throw PolicyError("the table's events are not the task's");
  }
  if (spec.durative_names.size() != task.durative_actions.size()) {
    throw PolicyError("the table's durative actions are not the task's");
  }
}

void export_json_lines(const PolicyTable& t, std::ostream& out, std::size_t limit) {
  out << header_json(t).dump() << '\n';
  std::size_t n = 0;
  t.for_each([&](const Fields& key, const TableEntry& e) {
    if (limit != 0 && n >= limit) return;
    ++n;
    json line = {{"key", key}, {"state", describe_key(t.spec, key)}};
    if (e.decision == kDecisionNone) {
      line["decision"] = nullptr;
      line["cost_to_go"] = nullptr;
    } else {
      line["decision"] = e.decision == kDecisionGoal ? "goal reached" : to_string(t.labels[e.decision]);
      line["cost_to_go"] = e.cost;
    }
    out << line.dump() << '\n';
  });
}

}  // namespace pddl::core::policy
