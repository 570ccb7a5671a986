#include "core/ground/ground_effects.h"

namespace pddl::core::grounding {

namespace {

// When an effect happens. DURATIVE_BODY: inside a durative action but not
// under at start / at end, where only #t effects belong.
enum class When { INSTANT, START, END, DURATIVE_BODY };

class Collector {
 public:
  Collector(ast::OperatorKind kind, Compiler& c, EffectOut& out, const std::string& where)
      : kind_(kind), c_(c), out_(out), where_(where) {}

  // `set` is the index of the conditional effect set being filled (-1: the
  // unconditional one).
  void collect(const ast::Effect& e, Binding& b, When when, int set) {
    using K = ast::EffectKind;
    switch (e.kind) {
      case K::AND:
        for (const ast::Effect& k : e.kids) collect(k, b, when, set);
        return;
      case K::AT_START:
      case K::AT_END:
        for (const ast::Effect& k : e.kids) {
          collect(k, b, e.kind == K::AT_START ? When::START : When::END, set);
        }
        return;
      case K::FORALL:
        c_.for_each_tuple(e.vars, b, [&]() {
          for (const ast::Effect& k : e.kids) collect(k, b, when, set);
        });
        return;
      case K::WHEN: when_effect(e, b, when, set); return;
      case K::ADD:
      case K::DELETE: {
        EffectSet* s = target(e, when, set);
        auto key = c_.atom_key(e.name, e.args, b);
        if (s == nullptr || !key) return;
        (e.kind == K::ADD ? s->adds : s->dels).push_back(c_.intern_atom(*key));
        return;
      }
      case K::ASSIGN:
      case K::INCREASE:
      case K::DECREASE:
      case K::SCALE_UP:
      case K::SCALE_DOWN:
        numeric(e, b, when, set);
        return;
    }
  }

 private:
  std::vector<EffectSet>& list(When when) {
    return when == When::START ? out_.start : when == When::END ? out_.end : out_.instant;
  }

  EffectSet* target(const ast::Effect& e, When when, int set) {
    if (when == When::DURATIVE_BODY) {
      c_.error(e.loc, "a discrete effect of a durative action must be 'at start' or 'at end', in " +
                          where_);
      return nullptr;
    }
    if (kind_ == ast::OperatorKind::PROCESS) {
      c_.error(e.loc, "a process can only have continuous (#t) effects, in " + where_);
      return nullptr;
    }
    return &list(when)[set < 0 ? 0 : static_cast<std::size_t>(set)];
  }

  void when_effect(const ast::Effect& e, Binding& b, When when, int set) {
    using K = ast::EffectKind;
    const ast::Effect* body = &e.kids[0];
    // (when (at start c) (at start e)): the body's tag says when.
    if (when == When::DURATIVE_BODY && (body->kind == K::AT_START || body->kind == K::AT_END)) {
      when = body->kind == K::AT_START ? When::START : When::END;
      body = &body->kids[0];
    }
    Condition cond = c_.cond(e.condition[0], b);
    if (cond.kind == Condition::Kind::FALSE) return;
    if (cond.kind == Condition::Kind::TRUE || when == When::DURATIVE_BODY) {
      collect(*body, b, when, set);
      return;
    }
    std::vector<EffectSet>& sets = list(when);
    if (set >= 0) {  // a nested when: both conditions must hold
      cond = make_and({sets[static_cast<std::size_t>(set)].condition, cond});
    }
    sets.push_back(EffectSet{std::move(cond), {}, {}, {}});
    collect(*body, b, when, static_cast<int>(sets.size()) - 1);
  }

  void numeric(const ast::Effect& e, Binding& b, When when, int set) {
    using K = ast::EffectKind;
    auto var = c_.fluent_target(e.args[0], b);
    if (!var) return;
    bool continuous = kind_ == ast::OperatorKind::PROCESS || when == When::DURATIVE_BODY;
    if (continuous && (e.kind == K::INCREASE || e.kind == K::DECREASE)) {
      if (!contains_hash_t(e.args[1])) {
        c_.error(e.loc, "a continuous effect needs #t (write (* #t rate)), in " + where_);
        return;
      }
      auto rate = c_.rate(e.args[1], b, where_);
      if (!rate) return;
      if (e.kind == K::DECREASE) rate = combine(Op::NEG, {std::move(*rate)});
      out_.continuous.push_back({NumVarId(*var), std::move(*rate)});
      return;
    }
    EffectSet* s = target(e, when, set);
    if (s == nullptr) return;
    AssignOp op = e.kind == K::ASSIGN     ? AssignOp::ASSIGN
                  : e.kind == K::INCREASE ? AssignOp::INCREASE
                  : e.kind == K::DECREASE ? AssignOp::DECREASE
                  : e.kind == K::SCALE_UP ? AssignOp::SCALE_UP
                                          : AssignOp::SCALE_DOWN;
    s->numeric.push_back({NumVarId(*var), op, c_.num(e.args[1], b)});
  }

  ast::OperatorKind kind_;
  Compiler& c_;
  EffectOut& out_;
  const std::string& where_;
};

}  // namespace

void collect_effects(const ast::Effect& e, Binding& b, ast::OperatorKind kind, Compiler& c,
                     EffectOut& out, const std::string& where) {
  When when = kind == ast::OperatorKind::DURATIVE_ACTION ? When::DURATIVE_BODY : When::INSTANT;
  Collector(kind, c, out, where).collect(e, b, when, -1);
}

}  // namespace pddl::core::grounding
