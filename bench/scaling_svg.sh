#!/usr/bin/env bash
# Draws the rover family's scaling table (rover_family.sh's OUT/scaling.csv)
# as an SVG: search time (s) and peak memory (MB) against journey length
# (m), on one logarithmic axis. Runs that did not solve (time or memory
# limit), or stopped with a plan whose gap to the optimum is not closed,
# are drawn as open circles: their values are where the search stopped,
# not what the problem needs; the proven gap is written beside them, and
# the threads (or ranks) used in the title.
#
#   bench/scaling_svg.sh OUT/scaling.csv > docs/rover-scaling.svg
set -eu
csv=${1:?usage: scaling_svg.sh scaling.csv}
sort -t, -k2,2g "$csv" | awk -F, '
  NR == 1 && $1 == "problem" { next }
  $1 == "problem" { next }
  { n++; x[n] = $2; st[n] = $3; t[n] = $4; m[n] = $5; g[n] = $7; th = ($8 == "" || $8 == "-") ? th : $8 }
  function X(v) { return 70 + (v / xmax) * 560 }
  function Y(v) { if (v < 0.01) v = 0.01; return 330 - (log(v) / log(10) - ymin) / (ymax - ymin) * 290 }
  END {
    xmax = 0; for (i = 1; i <= n; i++) if (x[i] > xmax) xmax = x[i]
    xmax = xmax < 1 ? 1 : xmax
    ymin = -1; ymax = 4
    printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"700\" height=\"390\" font-family=\"sans-serif\" font-size=\"12\">\n"
    printf "<rect width=\"700\" height=\"390\" fill=\"white\"/>\n"
    printf "<text x=\"350\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">Rover family: search time and peak memory against journey length%s</text>\n", th == "" ? "" : sprintf(" (%s thread%s)", th, th == 1 ? "" : "s")
    for (e = ymin; e <= ymax; e++) {
      y = Y(10 ^ e)
      printf "<line x1=\"70\" y1=\"%.1f\" x2=\"630\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", y, y
      printf "<text x=\"64\" y=\"%.1f\" text-anchor=\"end\">1e%d</text>\n", y + 4, e
    }
    step = xmax <= 10 ? 1 : (xmax <= 50 ? 5 : 10)
    for (v = 0; v <= xmax; v += step) {
      printf "<line x1=\"%.1f\" y1=\"330\" x2=\"%.1f\" y2=\"335\" stroke=\"black\"/>\n", X(v), X(v)
      printf "<text x=\"%.1f\" y=\"350\" text-anchor=\"middle\">%d</text>\n", X(v), v
    }
    printf "<line x1=\"70\" y1=\"330\" x2=\"630\" y2=\"330\" stroke=\"black\"/><line x1=\"70\" y1=\"40\" x2=\"70\" y2=\"330\" stroke=\"black\"/>\n"
    printf "<text x=\"350\" y=\"375\" text-anchor=\"middle\">journey (m)</text>\n"
    split("t m", series, " "); color["t"] = "#1f77b4"; color["m"] = "#d62728"
    for (s = 1; s <= 2; s++) {
      k = series[s]; pts = ""
      for (i = 1; i <= n; i++) { v = (k == "t") ? t[i] : m[i]; if (v == "-") continue; pts = pts sprintf("%.1f,%.1f ", X(x[i]), Y(v)) }
      printf "<polyline points=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n", pts, color[k]
      for (i = 1; i <= n; i++) {
        v = (k == "t") ? t[i] : m[i]; if (v == "-") continue
        open_gap = g[i] != "" && g[i] != "-" && g[i] + 0 > 0
        fill = st[i] == "solved" && !open_gap ? color[k] : "white"
        printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\" stroke=\"%s\" stroke-width=\"2\"/>\n", X(x[i]), Y(v), fill, color[k]
        if (k == "t" && open_gap) printf "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" font-size=\"11\">gap %s%%</text>\n", X(x[i]), Y(v) - 10, g[i]
      }
    }
    printf "<rect x=\"420\" y=\"250\" width=\"200\" height=\"64\" fill=\"white\" stroke=\"#999\"/>\n"
    printf "<line x1=\"430\" y1=\"266\" x2=\"455\" y2=\"266\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"462\" y=\"270\">search time (s)</text>\n", color["t"]
    printf "<line x1=\"430\" y1=\"284\" x2=\"455\" y2=\"284\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"462\" y=\"288\">peak memory (MB)</text>\n", color["m"]
    printf "<circle cx=\"442\" cy=\"302\" r=\"5\" fill=\"white\" stroke=\"black\" stroke-width=\"2\"/><text x=\"462\" y=\"306\">stopped at a limit (gap)</text>\n"
    printf "</svg>\n"
  }'
