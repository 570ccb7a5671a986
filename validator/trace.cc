#include "validator/trace.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <stdexcept>

extern char** environ;  // POSIX: passed on to rsvg-convert unchanged

namespace pddl::validator {
namespace {

// More labels than this along the top would overlap into a black smear, so
// past it only the violation is labelled (every happening still gets a line).
constexpr std::size_t MAX_LABELLED_MARKERS = 30;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Pixel coordinates: two decimals are finer than any screen.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Tick labels: short, and free of the noise of binary fractions (0.30000000000000004).
std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Shortens a label to about `room` pixels at `font_size` (sans-serif glyphs
// average a little over half the font size), marking the cut with "...".
std::string fit(const std::string& label, double room, double font_size) {
  std::size_t max_chars = static_cast<std::size_t>(std::max(4.0, room / (0.6 * font_size)));
  if (label.size() <= max_chars) return label;
  return label.substr(0, max_chars - 3) + "...";
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (v == 0) v = 0;  // -0 prints as 0
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ec == std::errc() ? end : buf);
}

void write_csv(std::ostream& out, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& rows) {
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << csv_field(names[i]);
  out << '\n';
  for (const std::vector<double>& row : rows) {
    if (row.size() != names.size()) {
      throw std::invalid_argument("write_csv: a row has " + std::to_string(row.size()) +
                                  " values for " + std::to_string(names.size()) + " columns");
    }
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out << ',';
      if (!std::isnan(row[i])) out << format_number(row[i]);
    }
    out << '\n';
  }
}

Axis nice_axis(double lo, double hi, int target_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    double pad = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  double raw = (hi - lo) / std::max(1, target_ticks);
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double norm = raw / magnitude;
  double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * magnitude;
  // The epsilons keep 2.9999999/1 from becoming a tick beyond the data.
  long first = static_cast<long>(std::floor(lo / step + 1e-9));
  long last = static_cast<long>(std::ceil(hi / step - 1e-9));
  Axis axis;
  axis.lo = first * step;
  axis.hi = last * step;
  for (long k = first; k <= last; ++k) {
    double tick = k * step;
    axis.ticks.push_back(std::fabs(tick) < step * 1e-9 ? 0.0 : tick);
  }
  return axis;
}

PlotGeometry::PlotGeometry(const std::vector<Series>& series, const PlotOptions& options)
    : options_(options) {
  double t_lo = INFINITY, t_hi = -INFINITY;
  for (const Series& s : series) {
    for (double t : s.t) {
      if (std::isfinite(t)) t_lo = std::min(t_lo, t), t_hi = std::max(t_hi, t);
    }
  }
  for (const Marker& m : options.markers) t_lo = std::min(t_lo, m.t), t_hi = std::max(t_hi, m.t);
  time_ = t_lo <= t_hi ? nice_axis(t_lo, t_hi, 8) : nice_axis(0, 1, 8);
  for (const Series& s : series) {
    double y_lo = INFINITY, y_hi = -INFINITY;
    for (double y : s.y) {
      if (std::isfinite(y)) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    }
    values_.push_back(y_lo <= y_hi ? nice_axis(y_lo, y_hi, 4) : nice_axis(0, 1, 4));
  }
}

double PlotGeometry::x_of(double t) const {
  double w = options_.width - options_.margin_left - options_.margin_right;
  return options_.margin_left + (t - time_.lo) / (time_.hi - time_.lo) * w;
}

double PlotGeometry::panel_top(std::size_t panel) const {
  return options_.margin_top + static_cast<double>(panel) *
                                   (options_.panel_height + options_.panel_gap);
}

double PlotGeometry::y_of(std::size_t panel, double y) const {
  const Axis& a = values_.at(panel);
  return panel_top(panel) + options_.panel_height -
         (y - a.lo) / (a.hi - a.lo) * options_.panel_height;
}

double PlotGeometry::height() const {
  double n = static_cast<double>(values_.size());
  if (values_.empty()) return options_.margin_top + options_.margin_bottom;
  return options_.margin_top + n * options_.panel_height + (n - 1) * options_.panel_gap +
         options_.margin_bottom;
}

namespace {

// Panel p's grid lines, tick labels (times only under the last panel) and frame.
void write_panel_frame(std::ostream& out, const PlotGeometry& geo, const PlotOptions& options, std::size_t p,
                       bool last) {
  const double left = options.margin_left, right = options.width - options.margin_right;
  const double top = geo.panel_top(p), bottom = top + options.panel_height;
  for (double tick : geo.value_axis(p).ticks) {
    double y = geo.y_of(p, tick);
    out << "<line x1=\"" << px(left) << "\" y1=\"" << px(y) << "\" x2=\"" << px(right)
        << "\" y2=\"" << px(y) << "\" stroke=\"#e0e0e0\"/>\n"
        << "<text x=\"" << px(left - 6) << "\" y=\"" << px(y + 4)
        << "\" text-anchor=\"end\">" << tick_label(tick) << "</text>\n";
  }
  for (double tick : geo.time_axis().ticks) {
    double x = geo.x_of(tick);
    out << "<line x1=\"" << px(x) << "\" y1=\"" << px(top) << "\" x2=\"" << px(x)
        << "\" y2=\"" << px(bottom) << "\" stroke=\"#e0e0e0\"/>\n";
    if (last) {
      out << "<text x=\"" << px(x) << "\" y=\"" << px(bottom + 15)
          << "\" text-anchor=\"middle\">" << tick_label(tick) << "</text>\n";
    }
  }
  out << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(right - left)
      << "\" height=\"" << px(options.panel_height)
      << "\" fill=\"none\" stroke=\"black\"/>\n";
}

// The series as polylines; NaN (an undefined fluent) breaks the line
// instead of drawing through it.
void write_series_line(std::ostream& out, const PlotGeometry& geo, const Series& s, std::size_t p) {
  std::string points;
  auto flush = [&] {
    if (!points.empty()) {
      out << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\""
          << points << "\"/>\n";
    }
    points.clear();
  };
  for (std::size_t i = 0; i < std::min(s.t.size(), s.y.size()); ++i) {
    if (!std::isfinite(s.y[i]) || !std::isfinite(s.t[i])) {
      flush();
      continue;
    }
    if (!points.empty()) points += ' ';
    points += px(geo.x_of(s.t[i])) + ',' + px(geo.y_of(p, s.y[i]));
  }
  flush();
}

// The happening markers of panel p; labels on the first panel only.
void write_markers(std::ostream& out, const PlotGeometry& geo, const PlotOptions& options, std::size_t p) {
  const double left = options.margin_left, right = options.width - options.margin_right;
  const double top = geo.panel_top(p), bottom = top + options.panel_height;
  const bool label_all = options.markers.size() <= MAX_LABELLED_MARKERS;
  for (const Marker& m : options.markers) {
    double x = geo.x_of(m.t);
    out << "<line x1=\"" << px(x) << "\" y1=\"" << px(top) << "\" x2=\"" << px(x)
        << "\" y2=\"" << px(bottom) << '"'
        << (m.is_violation ? " stroke=\"red\" stroke-width=\"2\""
                           : " stroke=\"#808080\" stroke-dasharray=\"4 3\"")
        << "/>\n";
    if (p != 0 || m.label.empty()) continue;
    if (m.is_violation) {
      // Level with the top of the first panel, on whichever side has room.
      bool left_half = x < (left + right) / 2;
      out << "<text x=\"" << px(left_half ? x + 4 : x - 4) << "\" y=\"" << px(top + 12)
          << "\" fill=\"red\" font-weight=\"bold\""
          << (left_half ? "" : " text-anchor=\"end\"") << '>' << xml_escape(m.label)
          << "</text>\n";
    } else if (label_all) {
      // Vertical, just right of the line, reading upwards from the panel's
      // foot; cut to the panel's height so it never runs into the title.
      double bx = x + 10, by = bottom - 4;
      out << "<text x=\"" << px(bx) << "\" y=\"" << px(by)
          << "\" font-size=\"9\" fill=\"#505050\" transform=\"rotate(-90 " << px(bx) << ' '
          << px(by) << ")\">" << xml_escape(fit(m.label, options.panel_height - 24, 9))
          << "</text>\n";
    }
  }
}

}  // namespace

void write_svg_plot(std::ostream& out, const std::vector<Series>& series,
                    const PlotOptions& options) {
  PlotGeometry geo(series, options);
  const double left = options.margin_left;
  const double right = options.width - options.margin_right;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(options.width)
      << "\" height=\"" << px(geo.height()) << "\" viewBox=\"0 0 " << px(options.width) << ' '
      << px(geo.height()) << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << px(options.width) << "\" height=\""
      << px(geo.height()) << "\" fill=\"white\"/>\n";
  if (!options.title.empty()) {
    out << "<text x=\"" << px(left) << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">"
        << xml_escape(options.title) << "</text>\n";
  }
  for (std::size_t p = 0; p < series.size(); ++p) {
    out << "<g class=\"panel\">\n"
        << "<text x=\"" << px(left) << "\" y=\"" << px(geo.panel_top(p) - 6) << "\" font-weight=\"bold\">"
        << xml_escape(series[p].name) << "</text>\n";
    write_panel_frame(out, geo, options, p, p + 1 == series.size());
    write_series_line(out, geo, series[p], p);
    write_markers(out, geo, options, p);
    out << "</g>\n";
  }
  if (!series.empty()) {
    double bottom = geo.panel_top(series.size() - 1) + options.panel_height;
    out << "<text x=\"" << px((left + right) / 2) << "\" y=\"" << px(bottom + 32)
        << "\" text-anchor=\"middle\">" << xml_escape(options.time_label) << "</text>\n";
  }
  out << "</svg>\n";
}

bool convert_svg_to_png(const std::string& svg_path, const std::string& png_path,
                        std::string& error) {
  const std::string missing =
      "PNG output needs rsvg-convert (Debian package librsvg2-bin); write an .svg plot instead";
  std::vector<std::string> args = {"rsvg-convert", "--format=png", "-o", png_path, svg_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    error = rc == ENOENT ? missing : "cannot run rsvg-convert: " + std::string(std::strerror(rc));
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      error = "lost track of rsvg-convert: " + std::string(std::strerror(errno));
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  error = WIFEXITED(status) && WEXITSTATUS(status) == 127
              ? missing
              : "rsvg-convert failed to turn " + svg_path + " into " + png_path;
  return false;
}

}  // namespace pddl::validator
