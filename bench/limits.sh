#!/usr/bin/env bash
# How closely --time-limit and --memory-limit hold, for both tools, on runs
# whose time or memory goes into different phases. Prints a table: the run,
# the limit, the exit code, the wall time and the peak resident memory
# (both from /usr/bin/time -v, so process start and exit are counted), and
# whether the limit held (time: at most LIMIT + 0.2 s; memory: at most
# 1.1 x LIMIT).
#
#   bench/limits.sh [TIME_LIMIT=2] [MEMORY_LIMIT_MB=200]
#
# Runs (the corpus row is skipped, saying so, without ../shared/benchmarks):
#   rover-10m          the default heuristic: its first estimate takes longer
#                      than any limit here (heuristic set-up inside the search)
#   rover-10m blind    blind search: the search itself runs into the limit
#   50 MB problem      generated (tens of millions of objects): parsing and
#                      type checking
#   corpus             generator-events--smtplan prob01: its heuristic takes
#                      over 0.1 s on some states (a run of 2 s used to end
#                      at 2.5 s)
#   validate replay    the heater plan of tests/bad/common: 1e6 s of a flow
#                      that is not polynomial (1e8 condition checks); time only
#   validate 50 MB     the generated problem, with the tank plan
#   validate trace     the heater plan over 1e5 s traced every 0.1 s (1e6
#                      samples, the cap); its memory row uses 50 MB
#
# Environment: BUILD=DIR as for the other bench scripts; OUT=DIR keeps logs.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
tlimit=${1:-2}
mlimit=${2:-200}
out=${OUT:-$(mktemp -d /tmp/limits.XXXXXX)}
mkdir -p "$out"
common=$root/tests/bad/common
corpus=$root/../shared/benchmarks

# The generated problem: a tank problem naming ~50 MB of objects.
big=$out/big-50mb.pddl
if [ ! -s "$big" ]; then
  awk 'BEGIN { printf "(define (problem big) (:domain tank)\n (:objects";
               for (i = 0; i < 4369066; ++i) printf " object%d", i;
               printf ")\n (:init (= (level) 0) (= (rate) 2) (= (target) 10) (= (capacity) 15))\n";
               printf " (:goal (and (closed-full) (not (spilled)))))\n" }' >"$big"
fi
# The traced heater plan: 1e5 s, 1e6 samples of every fluent.
trace_plan=$out/heater-1e5.plan
printf '0.000: (switch-on)\n100000.000: (switch-off)\n' >"$trace_plan"

printf '%-18s %-18s %5s %8s %8s %s\n' run limit exit wall_s peak_MB held
measure() {  # measure NAME KIND(time|memory) LIMIT TOOL ARGS...
  local name=$1 kind=$2 limit=$3 log
  shift 3
  log=$out/${name// /_}-$kind.log
  if [ "$kind" = time ]; then set -- "$@" --time-limit "$limit"; else set -- "$@" --memory-limit "$limit"; fi
  /usr/bin/time -v timeout 600 "$@" >"$out/stdout" 2>"$log"
  local rc wall peak held
  rc=$(sed -n 's/.*Exit status: //p' "$log")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$log" |
    awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf "%.2f", s }')
  peak=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$log" | awk '{ printf "%.0f", $1 / 1024 }')
  if [ "$kind" = time ]; then
    held=$(awk -v w="$wall" -v l="$limit" -v rc="$rc" 'BEGIN { print (w <= l + 0.2 && (rc == 5 || w < l)) ? "yes" : "NO" }')
  else
    held=$(awk -v p="$peak" -v l="$limit" 'BEGIN { print (p <= 1.1 * l) ? "yes" : "NO" }')
  fi
  printf '%-18s %-18s %5s %8s %8s %s\n' "$name" "--$kind-limit $limit" "$rc" "$wall" "$peak" "$held"
}
both() {  # both NAME TOOL ARGS...: the time limit, then the memory limit
  local name=$1
  shift
  measure "$name" time "$tlimit" "$@"
  measure "$name" memory "$mlimit" "$@"
}

rover=("$root/domains/rover-domain.pddl" "$root/problems/rover-10m.pddl")
both "rover-10m" "$planner" "${rover[@]}"
both "rover-10m blind" "$planner" "${rover[@]}" --heuristic blind
both "50 MB problem" "$planner" "$common/tank-domain.pddl" "$big"
gen=$corpus/generator-events--smtplan
if [ -d "$gen" ]; then
  both "corpus gen-events" "$planner" "$gen/gen_events_domain.pddl" "$gen/gen_events_prob01.pddl"
else
  echo "corpus gen-events: skipped, no corpus at $corpus"
fi
# The replay itself stays at a few MB: its row measures the deadline only.
measure "validate replay" time "$tlimit" "$validate" "$common/heater-domain.pddl" "$common/heater-problem.pddl" \
  "$common/heater-long.plan"
both "validate 50 MB" "$validate" "$common/tank-domain.pddl" "$big" "$common/tank.plan"
# The largest trace the step caps allow (1e6 samples) peaks near 80 MB, so
# its memory row has a ceiling of 50 MB, which the replay reaches.
trace=("$validate" "$common/heater-domain.pddl" "$common/heater-problem.pddl" "$trace_plan"
  --trace "$out/trace.csv" --trace-step 0.1)
measure "validate trace" time "$tlimit" "${trace[@]}"
measure "validate trace" memory 50 "${trace[@]}"
echo "logs in $out"
