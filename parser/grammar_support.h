// Internal to the parser: the helpers the grammar's actions call, kept out of
// grammar.yy so that the grammar file reads as a grammar. Included only by
// the generated parser (after grammar.hh) and by grammar_support.cc.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "parser/ast.h"
#include "parser/parse_state.h"

namespace pddl::detail {

using Location = Parser::location_type;

ast::SourceLocation at(const ParseState& st, const Location& loc);

template <typename T>
void append(std::vector<T>& to, std::vector<T> from) {
  for (T& x : from) to.push_back(std::move(x));
}

// A section or field that may appear once: a second one is an error.
template <typename T>
void set_once(ParseState& st, std::optional<T>& slot, T value, const std::string& keyword,
              const Location& where) {
  if (slot) {
    st.sink.error(at(st, where), "duplicate ':" + keyword + "' ignored");
    return;
  }
  slot = std::move(value);
}

ast::Condition cond(ast::ConditionKind kind, ast::SourceLocation loc,
                    std::vector<ast::Condition> kids = {});
ast::Effect eff(ast::EffectKind kind, ast::SourceLocation loc);
ast::Expr number(double value, ast::SourceLocation loc);
ast::Expr leaf(ast::ExprKind kind, std::string name, ast::SourceLocation loc);
ast::InitElement init(ast::InitKind kind, ast::SourceLocation loc);

// `- type` after a run of names types every name of the run.
void set_pending_types(ParseState& st, std::vector<ast::TypedName>& names,
                       const std::vector<std::string>& types, const Location& dash);
void set_result_type(ParseState& st, FunctionList& list, const std::string& type,
                     const Location& dash);
void check_number_type(ParseState& st, const std::string& type, const Location& where);

void check_requirements(ParseState& st, const std::vector<ast::Requirement>& reqs);
void check_operator(ParseState& st, const ast::Operator& op, const Location& keyword);
// The target of (increase f e) or (= f v) in :init, written as a bare name.
void check_fluent_head(ParseState& st, const ast::Expr& head);
void finish_domain(ParseState& st, const ast::Domain& domain);

void add_class_functions(ast::Domain& domain, const std::string& class_name,
                         const std::vector<ast::FunctionDecl>& functions);
ast::GlobalConstraint make_global_constraint(ParseState& st, std::string name,
                                             const ast::Operator& body, const Location& open);
ast::Metric make_metric(ParseState& st, const std::string& direction, const Location& where,
                        ast::Expr expr, const Location& open);

void extra_close_paren(ParseState& st, const Location& where);
void report_syntax_error(ParseState& st, const Location& where, const std::string& message);

// The text of a syntax error, as Bison's "detailed" messages word it but
// without their "syntax error, " prefix: "unexpected ')', expected '(' or
// name" (expected tokens are listed only when there are at most four).
// `keyword` is the text of an unknown ':keyword' (the lookahead), or empty:
// then the keyword itself is named, every expected token is listed, and the
// nearest expected keyword (edit distance) is suggested:
// "unexpected ':precondtion', expected one of ':parameters', ... or ')';
// did you mean ':precondition'?"
std::string syntax_error_text(const std::string& unexpected,
                              const std::vector<std::string>& expected,
                              const std::string& keyword);

}  // namespace pddl::detail
