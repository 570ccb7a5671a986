// Option value checks for the tools' command lines (CLI11 validators).
// CLI11's own PositiveNumber and NonNegativeNumber let NaN through (every
// comparison with it is false) and print their bounds with std::to_string,
// DBL_MAX in 309 digits. These accept finite numbers only, and say what was
// expected with numbers printed the way a person writes them; CLI11 puts
// the option's name in front ("--delta: must be a number > 0, not 'nan'"),
// and the tools exit with EXIT_USAGE. Header-only, like cli_main.h.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace pddl::cli {

// 6 significant digits, exponent when needed: 1e-09, 3600, 1.79769e+308.
inline std::string readable(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// The user's text, cut short: an option value may be a megabyte long.
inline std::string shown(const std::string& text) {
  return text.size() <= 40 ? text : text.substr(0, 32) + "...";
}

// The whole of `text` as a finite double.
inline bool parse_finite(const std::string& text, double& value) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

// A finite number in [lo, hi], or (lo, hi] with `lo_open`.
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
  std::string want = std::isinf(hi) ? std::string(lo_open ? "> " : ">= ") + readable(lo)
                     : lo_open    ? "> " + readable(lo) + " and <= " + readable(hi)
                                  : "from " + readable(lo) + " to " + readable(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        bool ok = parse_finite(text, v) && (lo_open ? v > lo : v >= lo) && v <= hi;
        return ok ? "" : "must be a number " + want + ", not '" + shown(text) + "'";
      },
      "NUMBER " + want);
}

inline CLI::Validator positive() { return number_in(0.0, HUGE_VAL, true); }
inline CLI::Validator non_negative() { return number_in(0.0, HUGE_VAL, false); }

// A whole number in [lo, hi].
inline CLI::Validator count_in(long lo, long hi) {
  std::string want = "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        long v = text.empty() ? 0 : std::strtol(text.c_str(), &end, 10);
        bool ok = !text.empty() && end == text.c_str() + text.size() && errno != ERANGE && v >= lo && v <= hi;
        return ok ? "" : "must be a whole number " + want + ", not '" + shown(text) + "'";
      },
      "INT " + want);
}

// The limits both tools take: a wall-clock deadline (at most 1e9 s, which
// the clock can still add) and a resident-memory ceiling in MB.
inline CLI::Validator time_limit() { return number_in(0.0, 1e9, true); }
inline CLI::Validator memory_limit() { return number_in(0.0, 1e9, true); }

}  // namespace pddl::cli
