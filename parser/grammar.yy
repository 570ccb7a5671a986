/* The PDDL+ grammar (Bison C++ skeleton). It builds the AST of parser/ast.h
   directly. Recovery: each bracketed construct has an `( error )` rule, so a
   mistake costs one construct and the rest of the file is still checked. */
%skeleton "lalr1.cc"
%require "3.8"
%expect 0
%defines "grammar.hh"
%define api.namespace {pddl::detail}
%define api.parser.class {Parser}
%define api.token.constructor
%define api.value.type variant
%define api.value.automove
%define api.filename.type {const std::string}
%define parse.error detailed
%locations

%parse-param {yyscan_t scanner} {ParseState& st}
%lex-param {yyscan_t scanner} {ParseState& st}

%code requires {
#include <string>
#include <vector>
#include "parser/ast.h"
#include "parser/parse_state.h"
}

%code {
#include "parser/grammar_support.h"
pddl::detail::Parser::symbol_type pddl_lex(pddl::detail::yyscan_t, pddl::detail::ParseState&);
#define yylex pddl_lex
}

%token END 0 "end of file"
%token LPAREN "'('" RPAREN "')'" MINUS "'-'" PLUS "'+'" STAR "'*'" SLASH "'/'" CARET "'^'"
%token LT "'<'" LE "'<='" EQ "'='" GE "'>='" GT "'>'"
%token HASH_T "'#t'" ELLIPSIS "'...'" AT_START "'at start'" AT_END "'at end'" OVER_ALL "'over all'"
%token <double> NUMBER "number"
%token <std::string> NAME "name" VARIABLE "variable" STRING "string" KEYWORD "':keyword'"
%token <std::string> DEFINE "'define'" DOMAIN "'domain'" PROBLEM "'problem'"
%token <std::string> AND "'and'" OR "'or'" NOT "'not'" IMPLY "'imply'" EXISTS "'exists'"
%token <std::string> FORALL "'forall'" WHEN "'when'" EITHER "'either'" PREFERENCE "'preference'"
%token <std::string> ASSIGN "'assign'" INCREASE "'increase'" DECREASE "'decrease'"
%token <std::string> SCALE_UP "'scale-up'" SCALE_DOWN "'scale-down'" AT "'at'"
%token <std::string> MODAL "modal operator"
%token <std::string> K_REQUIREMENTS "':requirements'" K_TYPES "':types'"
%token <std::string> K_CONSTANTS "':constants'" K_PREDICATES "':predicates'"
%token <std::string> K_FUNCTIONS "':functions'" K_CONSTRAINTS "':constraints'"
%token <std::string> K_ACTION "':action'" K_DURATIVE_ACTION "':durative-action'"
%token <std::string> K_PROCESS "':process'" K_EVENT "':event'" K_DERIVED "':derived'"
%token <std::string> K_CONSTRAINT "':constraint'" K_EXTERNAL_FUNCTIONS "':external-functions'"
%token <std::string> K_LIBRARY "':library'" K_CLASSES "':classes'" K_CLASS "':class'"
%token <std::string> K_PARAMETERS "':parameters'" K_PRECONDITION "':precondition'"
%token <std::string> K_CONDITION "':condition'" K_EFFECT "':effect'" K_DURATION "':duration'"
%token <std::string> K_DOMAIN "':domain'" K_OBJECTS "':objects'" K_INIT "':init'"
%token <std::string> K_GOAL "':goal'" K_METRIC "':metric'"

%type <std::string> name requirement_word cmp_op arith_op
%type <ast::Domain> domain_body
%type <ast::Problem> problem_body
%type <std::vector<ast::Requirement>> requirements
%type <std::vector<ast::TypedName>> typed_names typed_vars
%type <std::vector<std::string>> type names
%type <std::vector<ast::PredicateDecl>> predicate_decls
%type <FunctionList> function_decls
%type <ExternalList> external_decls
%type <ast::OperatorKind> operator_kind
%type <ast::Operator> operator_body
%type <ast::Condition> condition
%type <std::vector<ast::Condition>> conditions
%type <ast::Condition> modal_args
%type <ast::Effect> effect
%type <std::vector<ast::Effect>> effects
%type <ast::EffectKind> assign_op
%type <ast::Expr> expr term
%type <std::vector<ast::Expr>> exprs terms
%type <ast::InitElement> init_element
%type <std::vector<ast::InitElement>> init_elements

%start file

%%

file:
  %empty
| file definition
| file RPAREN   { extra_close_paren(st, @2); }
| file LPAREN error RPAREN
;

definition:
  LPAREN DEFINE LPAREN DOMAIN name RPAREN domain_body RPAREN
    { ast::Domain d = $7; d.name = $5; d.loc = at(st, @1); finish_domain(st, d);
      st.result.domains.push_back(std::move(d)); }
| LPAREN DEFINE LPAREN PROBLEM name RPAREN problem_body RPAREN
    { ast::Problem p = $7; p.name = $5; p.loc = at(st, @1);
      st.result.problems.push_back(std::move(p)); }
| LPAREN DEFINE error RPAREN
;

/* Soft keywords: words that are keywords in one place but fine names elsewhere. */
name: NAME | DOMAIN | PROBLEM | AT ;

/* ---------------------------------------------------------------- domain */

domain_body:
  %empty { }
| domain_body LPAREN K_REQUIREMENTS requirements RPAREN
    { $$ = $1; auto reqs = $4; check_requirements(st, reqs); $$.requirements_written = true;
      append($$.requirements, std::move(reqs)); }
| domain_body LPAREN K_TYPES typed_names RPAREN       { $$ = $1; append($$.types, $4); }
| domain_body LPAREN K_CONSTANTS typed_names RPAREN   { $$ = $1; append($$.constants, $4); }
| domain_body LPAREN K_PREDICATES predicate_decls RPAREN
    { $$ = $1; append($$.predicates, $4); }
| domain_body LPAREN K_FUNCTIONS function_decls RPAREN
    { $$ = $1; append($$.functions, $4.decls); }
| domain_body LPAREN K_EXTERNAL_FUNCTIONS external_decls RPAREN
    { $$ = $1; append($$.external_functions, $4.decls); }
| domain_body LPAREN K_CLASSES names RPAREN { $$ = $1; }
| domain_body LPAREN K_CLASS name LPAREN K_FUNCTIONS function_decls RPAREN RPAREN
    { $$ = $1; add_class_functions($$, $4, $7.decls); }
| domain_body LPAREN K_CONSTRAINTS condition RPAREN
    { $$ = $1; set_once(st, $$.constraints, $4, $3, @3); }
| domain_body LPAREN operator_kind name operator_body RPAREN
    { $$ = $1; ast::Operator op = $5; op.kind = $3; op.name = $4; op.loc = at(st, @2);
      check_operator(st, op, @3); $$.operators.push_back(std::move(op)); }
| domain_body LPAREN K_DERIVED LPAREN name typed_vars RPAREN condition RPAREN
    { $$ = $1; $$.derived.push_back({{$5, $6, at(st, @4)}, $8, at(st, @2)}); }
| domain_body LPAREN K_CONSTRAINT name operator_body RPAREN
    { $$ = $1; $$.global_constraints.push_back(make_global_constraint(st, $4, $5, @2)); }
| domain_body LPAREN error RPAREN { $$ = $1; }
;

requirements:
  %empty { }
| requirements requirement_word { $$ = $1; $$.push_back({$2, at(st, @2)}); }
;

/* A requirement flag may spell like a section keyword (:constraints). */
requirement_word:
  KEYWORD | K_REQUIREMENTS | K_TYPES | K_CONSTANTS | K_PREDICATES | K_FUNCTIONS
| K_CONSTRAINTS | K_ACTION | K_DURATIVE_ACTION | K_PROCESS | K_EVENT | K_DERIVED
| K_CONSTRAINT | K_EXTERNAL_FUNCTIONS | K_LIBRARY | K_CLASSES | K_CLASS | K_PARAMETERS
| K_PRECONDITION | K_CONDITION | K_EFFECT | K_DURATION | K_DOMAIN | K_OBJECTS | K_INIT
| K_GOAL | K_METRIC
;

typed_names:
  %empty { }
| typed_names name        { $$ = $1; $$.push_back({$2, {}, at(st, @2)}); }
| typed_names MINUS type  { $$ = $1; set_pending_types(st, $$, $3, @2); }
;

typed_vars:
  %empty { }
| typed_vars VARIABLE     { $$ = $1; $$.push_back({$2, {}, at(st, @2)}); }
| typed_vars MINUS type   { $$ = $1; set_pending_types(st, $$, $3, @2); }
;

type:
  name                            { $$.push_back($1); }
| LPAREN EITHER names RPAREN      { $$ = $3; }
;

names:
  %empty { }
| names name { $$ = $1; $$.push_back($2); }
;

predicate_decls:
  %empty { }
| predicate_decls LPAREN name typed_vars RPAREN
    { $$ = $1; $$.push_back({$3, $4, at(st, @3)}); }
| predicate_decls LPAREN error RPAREN { $$ = $1; }
;

function_decls:
  %empty { }
| function_decls LPAREN name typed_vars RPAREN
    { $$ = $1; $$.decls.push_back({$3, $4, "number", at(st, @3)}); }
| function_decls MINUS name
    { $$ = $1; set_result_type(st, $$, $3, @2); }
| function_decls LPAREN error RPAREN { $$ = $1; }
;

external_decls:
  %empty { }
| external_decls LPAREN K_LIBRARY STRING RPAREN { $$ = $1; $$.library = $4; }
| external_decls LPAREN name typed_vars RPAREN
    { $$ = $1; $$.decls.push_back({$3, $4, $$.library, at(st, @3)}); }
| external_decls MINUS name { $$ = $1; check_number_type(st, $3, @3); }
| external_decls LPAREN error RPAREN { $$ = $1; }
;

operator_kind:
  K_ACTION           { $$ = ast::OperatorKind::ACTION; }
| K_DURATIVE_ACTION  { $$ = ast::OperatorKind::DURATIVE_ACTION; }
| K_PROCESS          { $$ = ast::OperatorKind::PROCESS; }
| K_EVENT            { $$ = ast::OperatorKind::EVENT; }
;

/* Fields in any order; check_operator decides which belong to which kind. */
operator_body:
  %empty { }
| operator_body K_PARAMETERS LPAREN typed_vars RPAREN
    { $$ = $1; $$.params = $4; }
| operator_body K_PRECONDITION condition { $$ = $1; set_once(st, $$.condition, $3, $2, @2); }
| operator_body K_CONDITION condition    { $$ = $1; set_once(st, $$.condition, $3, $2, @2); }
| operator_body K_EFFECT effect          { $$ = $1; set_once(st, $$.effect, $3, $2, @2); }
| operator_body K_DURATION condition     { $$ = $1; set_once(st, $$.duration, $3, $2, @2); }
;

/* ------------------------------------------------------------ conditions */

condition:
  LPAREN RPAREN                      { $$ = cond(ast::ConditionKind::TRUE, at(st, @1)); }
| LPAREN AND conditions RPAREN       { $$ = cond(ast::ConditionKind::AND, at(st, @1), $3); }
| LPAREN OR conditions RPAREN        { $$ = cond(ast::ConditionKind::OR, at(st, @1), $3); }
| LPAREN NOT condition RPAREN        { $$ = cond(ast::ConditionKind::NOT, at(st, @1), {$3}); }
| LPAREN IMPLY condition condition RPAREN
    { $$ = cond(ast::ConditionKind::IMPLY, at(st, @1), {$3, $4}); }
| LPAREN EXISTS LPAREN typed_vars RPAREN condition RPAREN
    { $$ = cond(ast::ConditionKind::EXISTS, at(st, @1), {$6}); $$.vars = $4; }
| LPAREN FORALL LPAREN typed_vars RPAREN condition RPAREN
    { $$ = cond(ast::ConditionKind::FORALL, at(st, @1), {$6}); $$.vars = $4; }
| LPAREN name terms RPAREN
    { $$ = cond(ast::ConditionKind::ATOM, at(st, @1)); $$.name = $2; $$.args = $3; }
| LPAREN cmp_op expr expr RPAREN
    { $$ = cond(ast::ConditionKind::COMPARE, at(st, @1)); $$.name = $2; $$.args = {$3, $4}; }
| LPAREN AT_START condition RPAREN   { $$ = cond(ast::ConditionKind::AT_START, at(st, @1), {$3}); }
| LPAREN AT_END condition RPAREN     { $$ = cond(ast::ConditionKind::AT_END, at(st, @1), {$3}); }
| LPAREN OVER_ALL condition RPAREN   { $$ = cond(ast::ConditionKind::OVER_ALL, at(st, @1), {$3}); }
| LPAREN PREFERENCE name condition RPAREN
    { $$ = cond(ast::ConditionKind::PREFERENCE, at(st, @1), {$4}); $$.name = $3; }
| LPAREN PREFERENCE condition RPAREN
    { $$ = cond(ast::ConditionKind::PREFERENCE, at(st, @1), {$3}); }
| LPAREN MODAL modal_args RPAREN
    { $$ = $3; $$.kind = ast::ConditionKind::MODAL; $$.name = $2; $$.loc = at(st, @1); }
| LPAREN error RPAREN { $$ = cond(ast::ConditionKind::TRUE, at(st, @1)); }
;

conditions:
  %empty { }
| conditions condition { $$ = $1; $$.push_back($2); }
;

/* within / always-within / hold-during / hold-after take numbers first. */
modal_args:
  %empty { }
| modal_args NUMBER     { $$ = $1; $$.args.push_back(number($2, at(st, @2))); }
| modal_args condition  { $$ = $1; $$.kids.push_back($2); }
;

cmp_op: LT { $$ = "<"; } | LE { $$ = "<="; } | EQ { $$ = "="; } | GE { $$ = ">="; } | GT { $$ = ">"; } ;

/* ----------------------------------------------------------- expressions */

expr:
  NUMBER     { $$ = number($1, at(st, @1)); }
| name       { $$ = leaf(ast::ExprKind::NAME, $1, at(st, @1)); }
| VARIABLE   { $$ = leaf(ast::ExprKind::VARIABLE, $1, at(st, @1)); }
| HASH_T     { $$ = leaf(ast::ExprKind::HASH_T, "#t", at(st, @1)); }
| LPAREN arith_op exprs RPAREN
    { $$ = leaf(ast::ExprKind::APPLY, $2, at(st, @1)); $$.args = $3; }
| LPAREN name exprs RPAREN
    { $$ = leaf(ast::ExprKind::APPLY, $2, at(st, @1)); $$.args = $3; }
| LPAREN error RPAREN { $$ = number(0.0, at(st, @1)); }
;

exprs:
  %empty { }
| exprs expr { $$ = $1; $$.push_back($2); }
;

arith_op: PLUS { $$ = "+"; } | MINUS { $$ = "-"; } | STAR { $$ = "*"; } | SLASH { $$ = "/"; }
        | CARET { $$ = "^"; } ;

term:
  name       { $$ = leaf(ast::ExprKind::NAME, $1, at(st, @1)); }
| VARIABLE   { $$ = leaf(ast::ExprKind::VARIABLE, $1, at(st, @1)); }
;

terms:
  %empty { }
| terms term { $$ = $1; $$.push_back($2); }
;

/* --------------------------------------------------------------- effects */

effect:
  LPAREN RPAREN                  { $$ = eff(ast::EffectKind::AND, at(st, @1)); }
| LPAREN AND effects RPAREN      { $$ = eff(ast::EffectKind::AND, at(st, @1)); $$.kids = $3; }
| LPAREN name terms RPAREN
    { $$ = eff(ast::EffectKind::ADD, at(st, @1)); $$.name = $2; $$.args = $3; }
| LPAREN NOT LPAREN name terms RPAREN RPAREN
    { $$ = eff(ast::EffectKind::DELETE, at(st, @1)); $$.name = $4; $$.args = $5; }
| LPAREN FORALL LPAREN typed_vars RPAREN effect RPAREN
    { $$ = eff(ast::EffectKind::FORALL, at(st, @1)); $$.vars = $4; $$.kids = {$6}; }
| LPAREN WHEN condition effect RPAREN
    { $$ = eff(ast::EffectKind::WHEN, at(st, @1)); $$.condition = {$3}; $$.kids = {$4}; }
| LPAREN assign_op expr expr RPAREN
    { $$ = eff($2, at(st, @1)); $$.args = {$3, $4}; check_fluent_head(st, $$.args[0]); }
| LPAREN AT_START effect RPAREN  { $$ = eff(ast::EffectKind::AT_START, at(st, @1)); $$.kids = {$3}; }
| LPAREN AT_END effect RPAREN    { $$ = eff(ast::EffectKind::AT_END, at(st, @1)); $$.kids = {$3}; }
| LPAREN error RPAREN            { $$ = eff(ast::EffectKind::AND, at(st, @1)); }
;

effects:
  %empty { }
| effects effect { $$ = $1; $$.push_back($2); }
;

assign_op:
  ASSIGN      { $$ = ast::EffectKind::ASSIGN; }
| INCREASE    { $$ = ast::EffectKind::INCREASE; }
| DECREASE    { $$ = ast::EffectKind::DECREASE; }
| SCALE_UP    { $$ = ast::EffectKind::SCALE_UP; }
| SCALE_DOWN  { $$ = ast::EffectKind::SCALE_DOWN; }
;

/* --------------------------------------------------------------- problem */

problem_body:
  %empty { }
| problem_body LPAREN K_DOMAIN name RPAREN
    { $$ = $1; $$.domain_name = $4; $$.domain_name_loc = at(st, @4); }
| problem_body LPAREN K_REQUIREMENTS requirements RPAREN
    { $$ = $1; auto reqs = $4; check_requirements(st, reqs); append($$.requirements, std::move(reqs)); }
| problem_body LPAREN K_OBJECTS typed_names RPAREN  { $$ = $1; append($$.objects, $4); }
| problem_body LPAREN K_INIT init_elements RPAREN   { $$ = $1; append($$.init, $4); }
| problem_body LPAREN K_GOAL condition RPAREN       { $$ = $1; set_once(st, $$.goal, $4, $3, @3); }
| problem_body LPAREN K_CONSTRAINTS condition RPAREN
    { $$ = $1; set_once(st, $$.constraints, $4, $3, @3); }
| problem_body LPAREN K_METRIC name expr RPAREN
    { $$ = $1; set_once(st, $$.metric, make_metric(st, $4, @4, $5, @2), $3, @3); }
| problem_body LPAREN K_CONSTRAINT name operator_body RPAREN
    { $$ = $1; $$.global_constraints.push_back(make_global_constraint(st, $4, $5, @2)); }
| problem_body LPAREN error RPAREN { $$ = $1; }
;

init_elements:
  %empty { }
| init_elements init_element
    { $$ = $1;
      ast::InitElement e = $2;
      // A negated literal is meaningful inside a timed literal only.
      if (e.kind == ast::InitKind::NOT_ATOM) {
        st.sink.tolerated(e.loc, "negative literal '(not (" + e.name + " ...))' in :init; "
                          ":init lists only what is true");
      }
      $$.push_back(std::move(e)); }
| init_elements LPAREN error RPAREN { $$ = $1; }
;

init_element:
  LPAREN name terms RPAREN
    { $$ = init(ast::InitKind::ATOM, at(st, @1)); $$.name = $2; $$.args = $3; }
| LPAREN NOT LPAREN name terms RPAREN RPAREN
    { $$ = init(ast::InitKind::NOT_ATOM, at(st, @1)); $$.name = $4; $$.args = $5; }
| LPAREN EQ expr expr RPAREN
    { $$ = init(ast::InitKind::ASSIGN, at(st, @1)); $$.args = {$3, $4}; check_fluent_head(st, $$.args[0]); }
| LPAREN AT NUMBER init_element RPAREN
    { $$ = init(ast::InitKind::TIMED, at(st, @1)); $$.time = $3; $$.kids = {$4}; }
;

%%

void pddl::detail::Parser::error(const location_type& loc, const std::string& message) {
  report_syntax_error(st, loc, message);
}
