#!/usr/bin/env bash
# HDA* on threads against serial A* on the rover family
# (problems/rover-*.pddl, each with domains/rover-domain.pddl): for each
# problem, A* (--optimal --threads 1) and HDA* (--optimal --threads N),
# each run RUNS times, and a table of the median search time, the states
# expanded (summed over the threads), the speed-up (serial time over
# parallel time), the search overhead (expanded on N threads over expanded
# serially) and whether the optimal costs agree (they must).
#
#   bench/hda_threads.sh [TIME_LIMIT=300]
#
# Environment:
#   BUILD=DIR   build directory (default: build-bench, else build)
#   THREADS=N   the parallel run's threads (default 2)
#   RUNS=N      runs of each configuration (default 3); time is their median
#   ONLY=REGEX  only the problems whose file name matches REGEX
#   OUT=DIR     where the JSON statistics and logs go (default a temp dir)
#
# The machine's load average is printed before and after: other processes
# on the cores take time from the threads, and the speed-up with them.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-300}
threads=${THREADS:-2}
runs=${RUNS:-3}
only=${ONLY:-.}
out=${OUT:-$(mktemp -d /tmp/hda_threads.XXXXXX)}
mkdir -p "$out"
domain=$root/domains/rover-domain.pddl

# CPU seconds (user + system) of a whole run, from /usr/bin/time.
cpu() { tail -n 1 "$1" 2>/dev/null | awk '{ printf "%.2f", $1 + $2 }'; }
stat() { jq -r "(.rounds | last | $2) // \"-\"" "$1" 2>/dev/null || echo -; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

# run TAG PROBLEM THREADS: RUNS runs, JSON in $out/TAG.i.json
run() {
  for i in $(seq 1 "$runs"); do
    /usr/bin/time -f '%U %S' -o "$out/$1.$i.time" timeout $((limit + 60)) "$planner" "$domain" "$2" --optimal --threads "$3" --no-validate --quiet \
      --time-limit "$limit" --json "$out/$1.$i.json" >/dev/null 2>"$out/$1.$i.err"
  done
}

# The cores this run really has: the base problem serially, alone and as
# THREADS copies at once. Other processes on the machine show up here as
# fewer effective cores, and bound the speed-up below.
capacity() {
  local p=$root/problems/rover-problem.pddl one many
  "$planner" "$domain" "$p" --optimal --no-validate --quiet --json "$out/cap.json" >/dev/null 2>&1
  one=$(stat "$out/cap.json" .search_seconds)
  for i in $(seq 1 "$threads"); do
    "$planner" "$domain" "$p" --optimal --no-validate --quiet --json "$out/cap.$i.json" >/dev/null 2>&1 &
  done
  wait
  many=$(for i in $(seq 1 "$threads"); do stat "$out/cap.$i.json" .search_seconds; done | sort -g | tail -1)
  awk -v a="$one" -v b="$many" -v n="$threads" 'BEGIN { printf "%.2f (one serial run %.2f s; %d at once: %.2f s)", n * a / b, a, n, b }'
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "effective cores for $threads busy threads: $(capacity)"
printf '%-22s %7s %11s %11s %9s %9s %9s %9s %11s %11s %8s %9s %-6s\n' problem threads cost_serial cost_hda \
  serial_s hda_s cpu1_s cpuN_s exp_serial exp_hda speed-up overhead same
for p in "$root"/problems/rover-*.pddl; do
  name=$(basename "$p" .pddl)
  [[ $name =~ $only ]] || continue
  run "$name.serial" "$p" 1
  run "$name.hda" "$p" "$threads"
  s1=$(for i in $(seq 1 "$runs"); do stat "$out/$name.serial.$i.json" .search_seconds; done | median)
  sn=$(for i in $(seq 1 "$runs"); do stat "$out/$name.hda.$i.json" .search_seconds; done | median)
  c1=$(stat "$out/$name.serial.1.json" .cost)
  cn=$(stat "$out/$name.hda.1.json" .cost)
  e1=$(stat "$out/$name.serial.1.json" .expanded)
  en=$(for i in $(seq 1 "$runs"); do stat "$out/$name.hda.$i.json" .expanded; done | median)
  # Every parallel run must find the serial cost (to a relative 1e-9).
  same=yes
  for i in $(seq 1 "$runs"); do
    awk -v a="$c1" -v b="$(stat "$out/$name.hda.$i.json" .cost)" \
      'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a == b || d <= 1e-9 * a) }' || same=NO
  done
  u1=$(for i in $(seq 1 "$runs"); do cpu "$out/$name.serial.$i.time"; echo; done | median)
  un=$(for i in $(seq 1 "$runs"); do cpu "$out/$name.hda.$i.time"; echo; done | median)
  speed=$(awk -v a="$s1" -v b="$sn" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }')
  over=$(awk -v a="$e1" -v b="$en" 'BEGIN { if (a > 0) printf "%.3f", b / a; else print "-" }')
  fmt() { [ "$1" = - ] && echo - || printf "%.${2}f" "$1"; }
  printf '%-22s %7s %11s %11s %9s %9s %9s %9s %11s %11s %8s %9s %-6s\n' "$name" "$threads" "$(fmt "$c1" 3)" \
    "$(fmt "$cn" 3)" "$(fmt "$s1" 2)" "$(fmt "$sn" 2)" "$u1" "$un" "$e1" "$en" "$speed" "$over" "$same"
done
echo "  time: median of $runs runs of the search (--json search_seconds); expanded: serial run 1, HDA* median"
echo "  cpu1_s, cpuN_s: median CPU seconds (user + system) of the whole serial and parallel runs"
echo "  speed-up = serial_s / hda_s; overhead = exp_hda / exp_serial; same = every HDA* run found the serial cost"
echo "  (rover-small-battery has no plan: costs are '-', and same compares the two '-')"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "Machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
echo "JSON statistics and logs: $out"
