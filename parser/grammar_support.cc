// The grammar's actions: small builders and the checks that turn untidy but
// common input into `tolerated` warnings.
#include <algorithm>
#include <array>
#include <string_view>

#include "grammar.hh"
#include "parser/grammar_support.h"

namespace pddl::detail {

namespace {

constexpr std::array<std::string_view, 24> KNOWN_REQUIREMENTS = {
    "strips", "typing", "negative-preconditions", "disjunctive-preconditions", "equality",
    "existential-preconditions", "universal-preconditions", "quantified-preconditions",
    "conditional-effects", "fluents", "numeric-fluents", "object-fluents", "adl",
    "durative-actions", "duration-inequalities", "continuous-effects", "derived-predicates",
    "timed-initial-literals", "preferences", "constraints", "action-costs", "processes",
    "events", "modules"};

// `<` and `>` in a duration constraint mean the same as `<=`/`>=` for a
// planner that picks durations; VAL warns about them too.
void check_duration(ParseState& st, const ast::Condition& c) {
  if (c.kind == ast::ConditionKind::COMPARE && (c.name == "<" || c.name == ">")) {
    st.sink.warning(c.loc, "strict '" + c.name + "' in a duration constraint is read as '" +
                               c.name + "='");
  }
  for (const ast::Condition& kid : c.kids) check_duration(st, kid);
}

// Levenshtein distance, for suggestions (keywords are short).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The expected keyword nearest to `written` ("':precondition'" for
// ":precondtion"), or "" when none is close: at most a third of the
// keyword's letters may differ.
std::string nearest_keyword(const std::string& written, const std::vector<std::string>& expected) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, written.size() / 3) + 1;
  for (const std::string& e : expected) {
    // Token names of keywords are quoted: "':precondition'".
    if (e.size() < 3 || e[0] != '\'' || e[1] != ':' || e.back() != '\'') continue;
    std::size_t d = edit_distance(written, std::string_view(e).substr(1, e.size() - 2));
    if (d < best_distance) {
      best_distance = d;
      best = e;
    }
  }
  return best;
}

std::string join_or(const std::vector<std::string>& items, bool one_of) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += !one_of || i + 1 == items.size() ? " or " : ", ";
    text += items[i];
  }
  return (one_of && items.size() > 2 ? "one of " : "") + text;
}

}  // namespace

std::string syntax_error_text(const std::string& unexpected,
                              const std::vector<std::string>& expected,
                              const std::string& keyword) {
  if (unexpected.empty()) return "syntax error";
  if (keyword.empty()) {
    std::string text = "unexpected " + unexpected;
    if (!expected.empty() && expected.size() <= 4) text += ", expected " + join_or(expected, false);
    return text;
  }
  std::string written = ":" + keyword;
  std::string text = "unexpected '" + written + "'";
  if (!expected.empty()) text += ", expected " + join_or(expected, true);
  std::string near = nearest_keyword(written, expected);
  if (!near.empty()) text += "; did you mean " + near + "?";
  return text;
}

ast::SourceLocation at(const ParseState& st, const Location& loc) {
  return {st.file, loc.begin.line, loc.begin.column};
}

ast::Condition cond(ast::ConditionKind kind, ast::SourceLocation loc,
                    std::vector<ast::Condition> kids) {
  ast::Condition c;
  c.kind = kind;
  c.kids = std::move(kids);
  c.loc = std::move(loc);
  return c;
}

ast::Effect eff(ast::EffectKind kind, ast::SourceLocation loc) {
  ast::Effect e;
  e.kind = kind;
  e.loc = std::move(loc);
  return e;
}

ast::Expr number(double value, ast::SourceLocation loc) {
  ast::Expr e;
  e.kind = ast::ExprKind::NUMBER;
  e.number = value;
  e.loc = std::move(loc);
  return e;
}

ast::Expr leaf(ast::ExprKind kind, std::string name, ast::SourceLocation loc) {
  ast::Expr e;
  e.kind = kind;
  e.name = std::move(name);
  e.loc = std::move(loc);
  return e;
}

ast::InitElement init(ast::InitKind kind, ast::SourceLocation loc) {
  ast::InitElement e;
  e.kind = kind;
  e.loc = std::move(loc);
  return e;
}

void set_pending_types(ParseState& st, std::vector<ast::TypedName>& names,
                       const std::vector<std::string>& types, const Location& dash) {
  if (types.empty()) {
    st.sink.error(at(st, dash), "empty (either) type");
    return;
  }
  auto first = names.end();
  while (first != names.begin() && std::prev(first)->types.empty()) --first;
  if (first == names.end()) {
    st.sink.error(at(st, dash), "'- type' with no names before it");
    return;
  }
  for (auto it = first; it != names.end(); ++it) it->types = types;
}

void set_result_type(ParseState& st, FunctionList& list, const std::string& type,
                     const Location& dash) {
  if (list.typed == list.decls.size()) {
    st.sink.error(at(st, dash), "'- " + type + "' with no function before it");
    return;
  }
  for (std::size_t i = list.typed; i < list.decls.size(); ++i) list.decls[i].result_type = type;
  list.typed = list.decls.size();
}

void check_number_type(ParseState& st, const std::string& type, const Location& where) {
  if (type != "number") {
    st.sink.error(at(st, where), "external functions return numbers, not '" + type + "'");
  }
}

void check_requirements(ParseState& st, const std::vector<ast::Requirement>& reqs) {
  for (const ast::Requirement& r : reqs) {
    if (std::find(KNOWN_REQUIREMENTS.begin(), KNOWN_REQUIREMENTS.end(), r.name) ==
        KNOWN_REQUIREMENTS.end()) {
      st.sink.tolerated(r.loc, "unknown requirement ':" + r.name + "'");
    }
  }
}

void check_operator(ParseState& st, const ast::Operator& op, const Location& keyword) {
  const bool durative = op.kind == ast::OperatorKind::DURATIVE_ACTION;
  const std::string what = std::string(ast::to_string(op.kind)) + " '" + op.name + "'";
  if (durative && !op.duration) {
    st.sink.error(at(st, keyword), what + " has no :duration");
  }
  if (!durative && op.duration) {
    st.sink.error(op.duration->loc, ":duration in " + what + ", which is not durative");
  }
  if (op.duration) check_duration(st, *op.duration);
  if (!op.condition && op.kind == ast::OperatorKind::ACTION) {
    st.sink.tolerated(at(st, keyword), what + " has no :precondition");
  }
  if (!op.effect) st.sink.warning(at(st, keyword), what + " has no :effect");
}

void check_fluent_head(ParseState& st, const ast::Expr& head) {
  if (head.kind == ast::ExprKind::NAME) {
    st.sink.tolerated(head.loc, "fluent '" + head.name + "' written without parentheses");
  }
}

void finish_domain(ParseState& st, const ast::Domain& domain) {
  // After a syntax error the :requirements may be the section that was lost.
  if (!domain.requirements_written && st.syntax_errors == 0) {
    st.sink.tolerated(domain.loc, "domain '" + domain.name + "' has no :requirements");
  }
}

void add_class_functions(ast::Domain& domain, const std::string& class_name,
                         const std::vector<ast::FunctionDecl>& functions) {
  for (const ast::FunctionDecl& f : functions) {
    domain.external_functions.push_back({class_name + "." + f.name, f.params, class_name, f.loc});
  }
}

ast::GlobalConstraint make_global_constraint(ParseState& st, std::string name,
                                             const ast::Operator& body, const Location& open) {
  ast::GlobalConstraint g{std::move(name), body.params, {}, at(st, open)};
  if (body.effect || body.duration) {
    st.sink.error(g.loc, "(:constraint " + g.name + ") takes only :parameters and :condition");
  }
  if (body.condition) {
    g.condition = *body.condition;
  } else {
    st.sink.error(g.loc, "(:constraint " + g.name + ") has no :condition");
  }
  return g;
}

ast::Metric make_metric(ParseState& st, const std::string& direction, const Location& where,
                        ast::Expr expr, const Location& open) {
  if (direction != "minimize" && direction != "maximize") {
    st.sink.error(at(st, where), "expected 'minimize' or 'maximize', not '" + direction + "'");
  }
  return {direction != "maximize", std::move(expr), at(st, open)};
}

void extra_close_paren(ParseState& st, const Location& where) {
  if (st.syntax_errors > 0) return;  // most likely left over from the recovery
  st.sink.tolerated(at(st, where), "extra ')' after the end of (define ...)");
}

void report_syntax_error(ParseState& st, const Location& where, const std::string& message) {
  if (st.stop) return;  // the parse was cut short and already said why
  std::string text = message;
  constexpr std::string_view PREFIX = "syntax error, ";
  if (text.rfind(PREFIX, 0) == 0) text.erase(0, PREFIX.size());
  for (std::size_t pos; (pos = text.find("expecting")) != std::string::npos;) {
    text.replace(pos, 9, "expected");
  }
  if (st.last_token == Parser::token::ELLIPSIS) {
    text += " ('...' is a placeholder, not PDDL)";
  }
  ast::SourceLocation loc = at(st, where);
  st.sink.error(loc, text);
  // A section keyword right inside a top-level '(' after a define was closed:
  // an extra ')' ended the define early.
  if (st.depth == 1 && st.last_token != Parser::token::DEFINE && st.last_top_close.line > 0 &&
      text.find("expected 'define'") != std::string::npos) {
    st.sink.note(st.last_top_close, "this ')' closed (define ...); the sections after it are "
                                    "outside the definition (an extra ')' before it?)");
  }
  if (st.last_token == Parser::token::END && !st.open_parens.empty()) {
    st.sink.note(st.open_parens.front(), "this '(' is never closed");
  }
  if (++st.syntax_errors >= MAX_ERRORS) {
    st.sink.error(loc, "too many errors; stopping");
    st.stop = true;
  }
}

}  // namespace pddl::detail
