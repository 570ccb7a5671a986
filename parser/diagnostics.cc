#include "parser/diagnostics.h"

#include <ostream>
#include <string_view>
#include <utility>

namespace pddl {

namespace {

// Echoed input is cut to this many bytes (a 50 MB token stays readable).
constexpr std::size_t kMaxQuoted = 80;
constexpr std::size_t kQuotedKept = 60;
constexpr std::size_t kMaxMessage = 1000;

// Cuts `text` to at most `n` bytes without splitting a UTF-8 sequence.
std::string cut(std::string_view text, std::size_t n) {
  if (text.size() <= n) return std::string(text);
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return std::string(text.substr(0, n)) + "...";
}

// Control bytes (a NUL in a plan, an escape sequence) are shown, not sent
// to the terminal.
std::string escape_controls(std::string_view text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// Every 'quoted' run longer than kMaxQuoted is cut, then the whole message.
std::string readable(std::string_view message) {
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    std::size_t open = message.find('\'', i);
    std::size_t close = open == std::string_view::npos ? open : message.find('\'', open + 1);
    if (close == std::string_view::npos) {
      out += message.substr(i);
      break;
    }
    out += message.substr(i, open + 1 - i);
    std::string_view quoted = message.substr(open + 1, close - open - 1);
    out += quoted.size() > kMaxQuoted ? cut(quoted, kQuotedKept) : std::string(quoted);
    out += '\'';
    i = close + 1;
  }
  return escape_controls(cut(out, kMaxMessage));
}

}  // namespace

void DiagnosticSink::add(Diagnostic d) {
  d.message = readable(d.message);
  if (d.severity == Severity::ERROR) ++error_count_;
  if (d.severity == Severity::WARNING) ++warning_count_;
  diagnostics_.push_back(std::move(d));
}

void DiagnosticSink::error(const ast::SourceLocation& loc, std::string message) {
  add({Severity::ERROR, loc, std::move(message), false});
}

void DiagnosticSink::warning(const ast::SourceLocation& loc, std::string message) {
  add({Severity::WARNING, loc, std::move(message), false});
}

void DiagnosticSink::tolerated(const ast::SourceLocation& loc, std::string message) {
  add({strict_ ? Severity::ERROR : Severity::WARNING, loc, std::move(message), true});
}

void DiagnosticSink::note(const ast::SourceLocation& loc, std::string message) {
  add({Severity::NOTE, loc, std::move(message), false});
}

void DiagnosticSink::print(std::ostream& out) const {
  for (const Diagnostic& d : diagnostics_) out << format_diagnostic(d) << '\n';
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string text;
  if (!d.loc.file.empty()) {
    text += d.loc.file;
    if (d.loc.line > 0) {
      text += ':' + std::to_string(d.loc.line) + ':' + std::to_string(d.loc.column);
    }
    text += ": ";
  }
  switch (d.severity) {
    case Severity::NOTE: text += "note: "; break;
    case Severity::WARNING: text += "warning: "; break;
    case Severity::ERROR: text += "error: "; break;
  }
  text += d.message;
  return text;
}

}  // namespace pddl
