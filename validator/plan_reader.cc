#include "validator/plan_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

namespace pddl::validator {
namespace {

// A log full of unreadable lines should not bury the first message.
constexpr std::size_t MAX_ERRORS = 20;

struct Line {
  std::string_view text;
  int number = 0;  // 1-based
};

std::vector<Line> split_lines(std::string_view text) {
  // A UTF-8 byte order mark is not part of the first line (columns on line 1
  // then count from after it).
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<Line> lines;
  int number = 1;
  while (!text.empty()) {
    std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, number++});
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// Characters that may appear in an action or object name: anything that is
// not whitespace or plan punctuation (names like `back-to-360` or `L2`).
bool is_name_char(char c) {
  return !is_space(c) && c != '(' && c != ')' && c != '[' && c != ']' && c != ';';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool iequals_prefix(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (lower(s[i]) != lower(prefix[i])) return false;
  }
  return true;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && iequals_prefix(a, b);
}

bool starts_number(std::string_view s) {
  if (s.empty()) return false;
  char c = s[0];
  char next = s.size() > 1 ? s[1] : '\0';
  if (is_digit(c)) return true;
  if (c == '.') return is_digit(next);
  if (c == '-' || c == '+') return is_digit(next) || next == '.';
  return false;
}

enum class ItemKind { STEP, WAIT, PLAN_END, EVENT };

// One meaningful line of plan text, before the dialect is known.
struct Item {
  ItemKind kind = ItemKind::STEP;
  std::optional<double> time;
  std::string action;
  std::optional<double> bracket;  // STEP: duration; WAIT: the time waited to
  bool bare_name = false;         // Nyx: no parentheses around the action
  bool spaced_paren = false;      // UPMurphi/DiNo: `( action`
  bool colon = true;              // `t:` rather than `t`
  ast::SourceLocation loc;
};

// `; t: @PlanEND`, the plan end our planner declares in a comment: t.
std::optional<double> declared_plan_end(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  if (i >= line.size() || line[i] != ';') return std::nullopt;
  std::string_view rest = line.substr(i + 1);
  const std::size_t at = rest.find("@PlanEND");
  const std::size_t colon = rest.find(':');
  if (at == std::string_view::npos || colon == std::string_view::npos || colon > at) return std::nullopt;
  const std::string number(trim(rest.substr(0, colon)));
  if (number.empty() || !trim(rest.substr(colon + 1, at - colon - 1)).empty()) return std::nullopt;
  char* stop = nullptr;
  const double t = std::strtod(number.c_str(), &stop);
  if (stop != number.c_str() + number.size() || !std::isfinite(t) || t < 0) return std::nullopt;
  return t;
}

// `;` starts a comment, except inside brackets (LPG's `[D:1; C:0.1]`).
std::string_view strip_comment(std::string_view line) {
  int depth = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '[') ++depth;
    if (line[i] == ']' && depth > 0) --depth;
    if (line[i] == ';' && depth == 0) return line.substr(0, i);
  }
  return line;
}

// Parses one line; reports at most one error (the first thing wrong).
class LineParser {
 public:
  LineParser(const Line& line, const std::string& file, DiagnosticSink& sink)
      : text_(strip_comment(line.text)), line_(line.number), file_(file), sink_(sink) {}

  // nullopt for a blank or comment line, and when failed().
  std::optional<Item> parse() {
    skip_space();
    if (at_end()) return std::nullopt;
    Item item;
    item.loc = here();
    if (starts_number(rest())) {
      ast::SourceLocation at = here();
      item.time = number();
      if (!item.time) return std::nullopt;
      if (*item.time < 0) return fail_at(at, "a plan step cannot happen at a negative time");
      skip_space();
      if (peek() == ':') {
        ++pos_;
      } else {
        item.colon = false;
      }
      skip_space();
      if (at_end()) return fail("expected an action after the time");
    }
    if (!parse_body(item)) return std::nullopt;
    skip_space();
    if (item.kind == ItemKind::STEP && peek() == '[') {
      ast::SourceLocation at = here();
      item.bracket = bracketed_number("duration");
      if (!item.bracket) return std::nullopt;
      if (*item.bracket < 0) return fail_at(at, "a duration cannot be negative");
      skip_space();
    }
    if (!at_end()) {
      return fail("unexpected '" + std::string(trim(rest())) + "' after the " +
                  (item.kind == ItemKind::WAIT ? "waiting line" : "action"));
    }
    return item;
  }

  bool failed() const { return failed_; }

 private:
  bool parse_body(Item& item) {
    std::string_view r = rest();
    if (r[0] == '-' && r.find("waiting") != std::string_view::npos) return parse_waiting(item);
    if (iequals_prefix(r, "@planend")) {
      if (!item.time) return reject("'@PlanEND' needs a time before it");
      item.kind = ItemKind::PLAN_END;
      pos_ += 8;
      return true;
    }
    if (iequals_prefix(r, "[event]")) {
      item.kind = ItemKind::EVENT;
      pos_ += 7;
      skip_space();
      if (peek() != '(') return reject("expected '(' after '[event]'");
      return paren_action(item);
    }
    if (r[0] == '(') return paren_action(item);
    if (item.time && is_name_char(r[0])) {
      item.bare_name = true;
      item.action = words();
      return true;
    }
    if (item.time) return reject("expected '(' to start an action");
    return reject("expected a time or '(' to start a plan step");
  }

  // `-----waiting---- [t]`: ENHSP lets time pass until t.
  bool parse_waiting(Item& item) {
    item.kind = ItemKind::WAIT;
    while (peek() == '-') ++pos_;
    if (!iequals_prefix(rest(), "waiting")) return reject("expected 'waiting'");
    pos_ += 7;
    while (peek() == '-') ++pos_;
    skip_space();
    if (peek() != '[') return reject("expected '[' and the time waited to");
    item.bracket = bracketed_number("time");
    return item.bracket.has_value();
  }

  bool paren_action(Item& item) {
    ast::SourceLocation open = here();
    ++pos_;  // '('
    item.spaced_paren = is_space(peek());
    skip_space();
    if (peek() == ')' || at_end()) return reject("expected an action name after '('");
    item.action = words();
    skip_space();
    if (peek() == '(') return reject("unexpected '(' inside an action");
    if (peek() != ')') {
      return reject("expected ')' to close the action opened at column " +
                    std::to_string(open.column));
    }
    ++pos_;
    return true;
  }

  // Whitespace-separated names up to `)`, `[` or the end, lower-cased and
  // joined by single spaces.
  std::string words() {
    std::string out;
    for (;;) {
      skip_space();
      if (at_end() || !is_name_char(peek())) break;
      if (!out.empty()) out += ' ';
      while (!at_end() && is_name_char(peek())) out += lower(text_[pos_++]);
    }
    return out;
  }

  std::optional<double> bracketed_number(const std::string& what) {
    ++pos_;  // '['
    skip_space();
    // LPG writes `[D:1.0000; C:0.1000]`: duration and cost.
    bool lpg = iequals_prefix(rest(), "d:");
    if (lpg) pos_ += 2;
    std::optional<double> value = number(what);
    if (!value) return std::nullopt;
    skip_space();
    if (lpg && peek() == ';') {
      while (!at_end() && peek() != ']') ++pos_;
    }
    if (peek() != ']') return fail("expected ']' after the " + what);
    ++pos_;
    return value;
  }

  std::optional<double> number(const std::string& what = "time") {
    std::string_view r = rest();
    std::size_t skip = !r.empty() && r[0] == '+' ? 1 : 0;  // from_chars rejects '+'
    double value = 0;
    auto [end, ec] = std::from_chars(r.data() + skip, r.data() + r.size(), value);
    if (ec != std::errc() || end == r.data() + skip || !std::isfinite(value)) {
      return fail("expected a number for the " + what);
    }
    pos_ += static_cast<std::size_t>(end - r.data());
    return value;
  }

  std::nullopt_t fail(const std::string& message) { return fail_at(here(), message); }
  bool reject(const std::string& message) {
    fail(message);
    return false;
  }
  std::nullopt_t fail_at(const ast::SourceLocation& at, const std::string& message) {
    if (!failed_) sink_.error(at, message);
    failed_ = true;
    return std::nullopt;
  }

  std::string_view rest() const { return text_.substr(std::min(pos_, text_.size())); }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_space() {
    while (!at_end() && is_space(text_[pos_])) ++pos_;
  }
  ast::SourceLocation here() const { return {file_, line_, static_cast<int>(pos_) + 1}; }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_;
  const std::string& file_;
  DiagnosticSink& sink_;
  bool failed_ = false;
};

// ENHSP's console log: the plan is the block of step lines after the last
// "Found Plan:"; the rest (grounding, statistics) is not plan text.
std::optional<std::pair<std::size_t, std::size_t>> enhsp_log_section(
    const std::vector<Line>& lines) {
  std::optional<std::size_t> begin;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (iequals(trim(lines[i].text), "found plan:")) begin = i + 1;
  }
  if (!begin) return std::nullopt;
  std::size_t b = *begin;
  while (b < lines.size() && trim(lines[b].text).empty()) ++b;
  std::size_t e = b;
  while (e < lines.size()) {
    std::string_view t = trim(lines[e].text);
    if (t.empty() || !(starts_number(t) || t[0] == '(')) break;
    ++e;
  }
  return std::make_pair(b, e);
}

// "; --Plan #00001---" and "; -- Discretisation: 0.100" head UPMurphi/DiNo plans.
bool has_upmurphi_header(const std::vector<Line>& lines) {
  for (const Line& line : lines) {
    std::string_view t = trim(line.text);
    if (!t.empty() && t[0] == ';' &&
        (t.find("--Plan #") != std::string_view::npos ||
         t.find("Discretisation") != std::string_view::npos)) {
      return true;
    }
  }
  return false;
}

bool looks_like_planner_log(const std::vector<Line>& lines) {
  return std::any_of(lines.begin(), lines.end(), [](const Line& l) {
    std::string_view t = trim(l.text);
    return t == "Domain parsed" || t == "Problem parsed" || t.starts_with("Grounding");
  });
}

}  // namespace

std::optional<Plan> read_plan(std::string_view text, const std::string& file,
                              DiagnosticSink& sink) {
  std::vector<Line> lines = split_lines(text);
  std::size_t begin = 0, end = lines.size();
  std::optional<std::pair<std::size_t, std::size_t>> section = enhsp_log_section(lines);
  if (section) {
    std::tie(begin, end) = *section;
  } else if (looks_like_planner_log(lines)) {
    sink.error({file, 0, 0},
               "this looks like a planner log without a 'Found Plan:' section "
               "(did the planner find a plan?)");
    return std::nullopt;
  }

  std::vector<Item> items;
  std::size_t errors = 0;
  std::optional<double> declared_end;
  for (std::size_t i = begin; i < end; ++i) {
    if (auto t = declared_plan_end(lines[i].text)) declared_end = std::max(declared_end.value_or(*t), *t);
    LineParser parser(lines[i], file, sink);
    std::optional<Item> item = parser.parse();
    if (parser.failed()) {
      if (++errors == MAX_ERRORS) {
        sink.note({file, lines[i].number, 0}, "too many errors; giving up on this plan");
        return std::nullopt;
      }
      continue;
    }
    if (item) items.push_back(std::move(*item));
  }

  // A plan is timed or untimed throughout; a mixture is ambiguous.
  const Item* first_timed = nullptr;
  const Item* first_untimed = nullptr;
  for (const Item& item : items) {
    if (item.kind != ItemKind::STEP && item.kind != ItemKind::EVENT) continue;
    const Item*& first = item.time ? first_timed : first_untimed;
    if (!first) first = &item;
  }
  if (first_timed && first_untimed) {
    sink.error(first_untimed->loc, "plan step without a time, but the step at line " +
                                       std::to_string(first_timed->loc.line) + " has one");
    ++errors;
  }
  if (errors > 0) return std::nullopt;

  Plan plan;
  plan.timed = first_untimed == nullptr;
  bool any_wait = false, any_bare = false, any_spaced = false;
  std::optional<double> plan_end, last_wait;
  double next_untimed = 0;
  for (Item& item : items) {
    if (item.time && !item.colon && !item.bare_name) {
      sink.tolerated(item.loc, "time without ':' after it");
    }
    any_bare = any_bare || item.bare_name;
    any_spaced = any_spaced || item.spaced_paren;
    switch (item.kind) {
      case ItemKind::WAIT:
        any_wait = true;
        last_wait = std::max(last_wait.value_or(*item.bracket), *item.bracket);
        break;
      case ItemKind::PLAN_END:
        any_wait = true;
        plan_end = std::max(plan_end.value_or(*item.time), *item.time);
        break;
      case ItemKind::EVENT:
        plan.annotated_events.push_back({*item.time, std::move(item.action), std::nullopt, item.loc});
        break;
      case ItemKind::STEP: {
        double time = item.time ? *item.time : next_untimed++;
        // Nyx writes [0.0] after every instantaneous action.
        if (item.bare_name && item.bracket == 0.0) item.bracket.reset();
        plan.steps.push_back({time, std::move(item.action), item.bracket, item.loc});
        break;
      }
    }
  }
  plan.end_time = plan_end ? plan_end : last_wait;
  plan.declared_end = declared_end;

  if (section) {
    plan.dialect = DIALECT_ENHSP_LOG;
  } else if (any_wait) {
    plan.dialect = DIALECT_ENHSP;
  } else if (any_bare) {
    plan.dialect = DIALECT_NYX;
  } else if (any_spaced || has_upmurphi_header(lines)) {
    plan.dialect = DIALECT_UPMURPHI;
  } else if (!plan.timed) {
    plan.dialect = DIALECT_SEQUENTIAL;
  } else {
    plan.dialect = DIALECT_VAL;
  }
  return plan;
}

std::optional<Plan> read_plan_file(const std::string& path, DiagnosticSink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.error({path, 0, 0}, "cannot open plan file");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_plan(text.str(), path, sink);
}

}  // namespace pddl::validator
