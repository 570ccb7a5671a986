// Text for people: names of violations, and describe(), which renders an
// Outcome with the names from the Task and the violated comparison written
// out in infix. Never called by the simulator itself.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/task/expression.h"
#include "core/sim/simulator.h"

namespace pddl::core {

const char* to_string(Violation v) {
  switch (v) {
    case Violation::NONE: return "ok";
    case Violation::PRECONDITION: return "precondition violated";
    case Violation::DURATION: return "duration constraint violated";
    case Violation::MUTEX: return "mutex (interfering snaps in one happening)";
    case Violation::EVENT_TWICE: return "event would fire twice at one instant";
    case Violation::EVENT_NOT_FALSIFIED: return "event does not falsify its own precondition";
    case Violation::EVENT_IN_INITIAL: return "event enabled in the initial state";
    case Violation::CASCADE_LIMIT: return "event cascade does not end";
    case Violation::INVARIANT: return "over-all condition violated";
    case Violation::GLOBAL_CONSTRAINT: return "global constraint violated";
    case Violation::INTEGRATION: return "integration failed";
    case Violation::BAD_REQUEST: return "bad request";
    case Violation::ZENO: return "endless switching at one instant (Zeno)";
  }
  return "?";
}

const char* to_string(Subject s) {
  switch (s) {
    case Subject::NONE: return "";
    case Subject::ACTION: return "action";
    case Subject::DURATIVE_START: return "start of";
    case Subject::DURATIVE_END: return "end of";
    case Subject::DURATIVE_OVER_ALL: return "over all of";
    case Subject::EVENT: return "event";
    case Subject::PROCESS: return "process";
    case Subject::TIMED_EFFECT: return "timed effect";
    case Subject::GLOBAL_CONSTRAINT: return "constraint";
  }
  return "?";
}

namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string infix(const Task& task, const NumExpr& e) {
  std::vector<std::string> st;
  auto binary = [&](const char* op) {
    std::string b = st.back();
    st.pop_back();
    st.back() = "(" + st.back() + " " + op + " " + b + ")";
  };
  auto call = [&](const std::string& name, std::size_t n) {
    std::string r = name + "(";
    for (std::size_t i = st.size() - n; i < st.size(); ++i) {
      r += st[i];
      if (i + 1 < st.size()) r += ", ";
    }
    st.resize(st.size() - n);
    st.push_back(r + ")");
  };
  for (const Instr& in : e.code) {
    switch (in.op) {
      case Op::CONST: st.push_back(number(in.value)); break;
      case Op::VAR: {
        const auto i = static_cast<std::size_t>(in.index);
        st.push_back(i < task.numvar_names.size() ? task.numvar_names[i] : "?");
        break;
      }
      case Op::TIME: st.push_back("total-time"); break;
      case Op::DURATION: st.push_back("?duration"); break;
      case Op::ADD: binary("+"); break;
      case Op::SUB: binary("-"); break;
      case Op::MUL: binary("*"); break;
      case Op::DIV: binary("/"); break;
      case Op::POW: binary("^"); break;
      case Op::NEG: st.back() = "-" + st.back(); break;
      case Op::SQRT: call("sqrt", 1); break;
      case Op::EXP: call("exp", 1); break;
      case Op::LOG: call("log", 1); break;
      case Op::SIN: call("sin", 1); break;
      case Op::COS: call("cos", 1); break;
      case Op::TAN: call("tan", 1); break;
      case Op::ABS: call("abs", 1); break;
      case Op::ATAN2: call("atan2", 2); break;
      case Op::MIN: call("min", in.arity); break;
      case Op::MAX: call("max", in.arity); break;
      case Op::EXTERNAL: {
        const auto i = static_cast<std::size_t>(in.index);
        call(i < task.externals.size() ? task.externals[i].name : "external", in.arity);
        break;
      }
    }
  }
  return st.empty() ? "?" : st.back();
}

std::string subject_name(const Task& task, Subject s, std::int32_t index) {
  const auto i = static_cast<std::size_t>(index);
  if (index < 0) return "";
  switch (s) {
    case Subject::ACTION: return i < task.actions.size() ? task.actions[i].name : "?";
    case Subject::DURATIVE_START:
    case Subject::DURATIVE_END:
    case Subject::DURATIVE_OVER_ALL:
      return i < task.durative_actions.size() ? task.durative_actions[i].name : "?";
    case Subject::EVENT: return i < task.events.size() ? task.events[i].name : "?";
    case Subject::PROCESS: return i < task.processes.size() ? task.processes[i].name : "?";
    case Subject::TIMED_EFFECT: {
      if (i >= task.timed_effects.size()) return "?";
      std::string r = "at ";
      r += number(task.timed_effects[i].time);
      return r;
    }
    case Subject::GLOBAL_CONSTRAINT: {
      auto i = static_cast<std::size_t>(index);
      if (i < task.global_constraint_names.size() && !task.global_constraint_names[i].empty()) {
        return task.global_constraint_names[i];
      }
      std::string r = "#";
      r += std::to_string(index);
      return r;
    }
    case Subject::NONE: return "";
  }
  return "";
}

}  // namespace

std::string describe(const Task& task, const Outcome& o) {
  if (o.ok()) return "ok";
  std::string r = to_string(o.violation);
  if (o.subject != Subject::NONE) {
    r += std::string(": ") + to_string(o.subject) + " '" + subject_name(task, o.subject, o.index) + "'";
  }
  if (o.violation == Violation::MUTEX && o.other_subject != Subject::NONE) {
    r += std::string(" and ") + to_string(o.other_subject) + " '" +
         subject_name(task, o.other_subject, o.other) + "'";
  }
  r += " at t=" + number(o.time);
  if (o.has_comparison) {
    r += ": ";
    if (o.comparison) {
      r += infix(task, o.comparison->lhs) + " " + to_string(o.op) + " " +
           infix(task, o.comparison->rhs) + " is ";
    } else if (o.violation == Violation::DURATION) {
      // [DurationNonNegative] is the bound 0 of every duration.
      const bool non_negative = o.op == CmpOp::GE && o.rhs == 0.0;
      r += "?duration " + std::string(to_string(o.op)) + (non_negative ? " 0 is " : " bound is ");
    }
    if (std::isnan(o.lhs) || std::isnan(o.rhs)) {
      // [UnassignedFluent]: NaN is a fluent with no value, not a number.
      r += "undefined: it reads a fluent that has no value";
    } else {
      r += number(o.lhs) + " " + to_string(o.op) + " " + number(o.rhs) +
           " (off by " + number(std::fabs(o.lhs - o.rhs)) + ")";
    }
  } else if (o.atom.valid()) {
    const auto i = o.atom.index();
    r += ": (" + (i < task.atom_names.size() ? task.atom_names[i] : std::string("?")) + ") is " +
         (o.violation == Violation::PRECONDITION ? "not as required" : "violated");
  }
  if (o.violation == Violation::INTEGRATION) r += std::string(": ") + to_string(o.integration);
  return r;
}

}  // namespace pddl::core
