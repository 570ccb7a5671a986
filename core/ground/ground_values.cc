#include "core/ground/ground_values.h"

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "parser/printer.h"

namespace pddl::core::grounding {

namespace {

// How the effects of the task change each fluent (by provisional id).
struct Writes {
  std::vector<bool> assigned;  // assign, scale-up, scale-down
  std::vector<bool> changed;   // any effect, discrete or continuous

  explicit Writes(const Task& task, std::size_t n) : assigned(n, false), changed(n, false) {
    auto sets = [&](const std::vector<EffectSet>& list) {
      for (const EffectSet& e : list) add(e);
    };
    auto rates = [&](const std::vector<ContinuousEffect>& list) {
      for (const ContinuousEffect& c : list) mark(c.var.index(), false);
    };
    for (const Action& a : task.actions) sets(a.effects);
    for (const Event& e : task.events) sets(e.effects);
    for (const Process& p : task.processes) rates(p.rates);
    for (const DurativeAction& d : task.durative_actions) {
      sets(d.start_effects);
      sets(d.end_effects);
      rates(d.continuous);
    }
    for (const TimedEffect& t : task.timed_effects) add(t.effect);
  }

  void add(const EffectSet& e) {
    for (const NumericEffect& n : e.numeric) {
      mark(n.var.index(), n.op != AssignOp::INCREASE && n.op != AssignOp::DECREASE);
    }
  }

  void mark(std::size_t v, bool assigns) {
    if (v >= changed.size()) return;
    changed[v] = true;
    if (assigns) assigned[v] = true;
  }
};

// The innermost sub-expression of `e` whose value is not a finite number.
const ast::Expr* first_not_finite(Compiler& c, const ast::Expr& e) {
  for (const ast::Expr& a : e.args) {
    if (const ast::Expr* bad = first_not_finite(c, a)) return bad;
  }
  Binding none;
  NumExpr v = c.num(e, none);
  return v.is_constant() && !std::isfinite(v.code[0].value) ? &e : nullptr;
}

std::string why_not_finite(const ast::Expr& e) {
  if (e.kind == ast::ExprKind::APPLY) {
    if (e.name == "/") return " divides by zero";
    if (e.name == "sqrt") return " is the square root of a negative number";
    if (e.name == "log") return " is the logarithm of a number that is not positive";
  }
  return " is not a finite number";
}

// One warning per place a fluent with no value is first read, naming the
// first such fluent and counting the others read there.
// Places in file order: (file, line, column).
using Place = std::tuple<std::string, int, int>;
using ByPlace = std::map<Place, std::pair<ast::SourceLocation, std::vector<std::string>>>;

void warn_at_reads(const ByPlace& by_place, const std::string& what, DiagnosticSink& sink) {
  for (const auto& [place, entry] : by_place) {
    const auto& [loc, names] = entry;
    std::string text = names.front() + what;
    if (names.size() > 1) {
      text += " (and " + std::to_string(names.size() - 1) + " more fluent" +
              (names.size() > 2 ? "s" : "") + " read here with no value)";
    }
    sink.warning(loc, text);
  }
}

Place place_key(const ast::SourceLocation& loc) { return {loc.file, loc.line, loc.column}; }

}  // namespace

std::string fluent_text(const SymbolTable& symbols, const Key& key) {
  std::string s = "(";
  s += symbols.functions[static_cast<std::size_t>(key.symbol)].name;
  for (int o : key.args) {
    s += ' ';
    s += o >= 0 ? symbols.object_names[static_cast<std::size_t>(o)] : std::string("?");
  }
  s += ')';
  return s;
}

bool check_finite_init(Compiler& compiler, const ast::Expr& value, const std::string& fluent,
                       DiagnosticSink& sink) {
  const ast::Expr* bad = first_not_finite(compiler, value);
  if (bad == nullptr) return true;
  sink.error(bad->loc, "the initial value of " + fluent + " is not a number: " + print(*bad) +
                           why_not_finite(*bad));
  return false;
}

bool check_unvalued_fluents(const UnvaluedInput& in, std::vector<double>& initial,
                            DiagnosticSink& sink) {
  const ast::SourceLocation metric_loc = in.metric ? in.metric->expr.loc : ast::SourceLocation{};
  if (!in.reads.unvalued_in_metric.empty()) {
    sink.error(metric_loc, "the metric can only be undefined: " +
                               fluent_text(in.symbols, in.reads.unvalued_in_metric.front()) +
                               " has no value in :init and no effect gives it one");
    return false;
  }
  if (in.task.metric && in.task.metric->expr.is_constant() &&
      std::isnan(in.task.metric->expr.code[0].value)) {
    sink.error(metric_loc, "the metric is not a number: " + print(in.metric->expr));
    return false;
  }
  const std::size_t n = in.numvars.size();
  initial.resize(n, std::numeric_limits<double>::quiet_NaN());
  Writes writes(in.task, n);
  ByPlace read, counters, dead;
  for (std::size_t v = 0; v < n; ++v) {
    if (!std::isnan(initial[v]) || v >= in.reads.first.size() || in.reads.first[v].line == 0) continue;
    const ast::SourceLocation& loc = in.reads.first[v];
    const std::string name = fluent_text(in.symbols, in.numvars.key(static_cast<int>(v)));
    // A cost counter: VAL's increase reads it as 0 the first time, so it
    // holds the sum of its increases; starting it at 0 says the same.
    if (!in.reads.outside_metric[v] && !writes.assigned[v] && writes.changed[v]) {
      initial[v] = 0.0;
      auto& e = counters[place_key(loc)];
      e.first = loc;
      e.second.push_back(name);
      continue;
    }
    auto& e = read[place_key(loc)];
    e.first = loc;
    e.second.push_back(name);
  }
  for (const auto& [key, loc] : in.reads.unvalued_static) {
    auto& e = dead[place_key(loc)];
    e.first = loc;
    e.second.push_back(fluent_text(in.symbols, key));
  }
  warn_at_reads(counters, " has no value in :init; only increase and decrease change it and only the "
                          "metric reads it, so it starts at 0, as VAL's increase reads an unassigned fluent",
                sink);
  warn_at_reads(read, " has no value in :init; where it is read before an effect assigns it, a comparison "
                      "that reads it is false and increase or decrease start it from 0, as VAL reads an "
                      "unassigned fluent", sink);
  warn_at_reads(dead, " has no value in :init and no effect gives it one: a comparison that reads it is "
                      "always false", sink);
  return true;
}

}  // namespace pddl::core::grounding
