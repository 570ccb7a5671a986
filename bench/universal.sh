#!/usr/bin/env bash
# The universal plan of a rover problem (docs/universal.md), measured: the
# table over the whole reachable space (states, time, peak memory, table
# size) beside UPMurphi's figures, the initial cost to go against A*'s
# optimum, the closed loop from the initial state and from N perturbed
# starts drawn from the table's own states, a check of "no plan" verdicts
# (and a few costs) against blind A* from the same starts, and how many
# exact random perturbations fall outside the table. Ends with the machine.
#
#   bench/universal.sh [PROBLEM=problems/rover-problem.pddl] [N=1000]
#
# Environment:
#   BUILD=DIR    build directory (default build-bench, else build)
#   OUT=DIR      where the table, samples, JSON and logs go (default a temp dir)
#   BLIND=K      how many "no plan" starts (and as many with a plan) to check
#                with blind A* (default 10; each can take a minute)
#   RANGE=...    the perturbation ranges (default d+s=-3:3,v=-1.5:1.5,charge=-40:0)
#   LIMIT=S      the planner's time limit for the table (default 7200)
#   REUSE=1      use the table, samples and statistics already in OUT (from an
#                earlier run of this script) instead of building them again
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
problem=${1:-$root/problems/rover-problem.pddl}
n=${2:-1000}
out=${OUT:-$(mktemp -d /tmp/universal.XXXXXX)}
mkdir -p "$out"
domain=$root/domains/rover-domain.pddl
lib="--external-path $build/domains"
range=${RANGE:-d+s=-3:3,v=-1.5:1.5,charge=-40:0}
blind=${BLIND:-10}
echo "problem $(basename "$problem"), $n perturbed starts, ranges $range; output in $out"

# 1. A*'s optimum, for the initial cost to go to equal.
"$planner" "$domain" "$problem" $lib --json "$out/astar.json" >/dev/null 2>"$out/astar.err"
optimum=$(jq -r '.rounds[0].cost' "$out/astar.json")

# 2. The table, timed, with the perturbed starts drawn from it.
rc=0
if [ -z "${REUSE:-}" ]; then
  /usr/bin/time -f '%e %M' -o "$out/universal.time" "$planner" "$domain" "$problem" $lib \
    --universal "$out/table.pol" --universal-samples "$out/samples.jsonl" --samples "$n" --sample-range "$range" \
    --time-limit "${LIMIT:-7200}" --json "$out/universal.json" >/dev/null 2>"$out/universal.err"
  rc=$?
fi
if [ $rc -ne 0 ] && [ $rc -ne 4 ]; then
  echo "planner --universal failed (exit $rc):"; tail -3 "$out/universal.err"; exit 1
fi
read -r wall rss_kb <"$out/universal.time"
u() { jq -r ".universal.$1" "$out/universal.json"; }
j0=$(jq -r '.universal.root_cost_to_go[0]' "$out/universal.json")
printf '\n%-34s %12s %12s %10s %10s %12s\n' "" "states" "with a plan" "time_s" "peak_MB" "table_MB"
printf '%-34s %12s %12s %10s %10s %12s\n' "UPMurphi (the paper)" 939,477 - 2,257 500 -
printf '%-34s %12s %12s %10.0f %10.0f %12.1f\n' "planner --universal (this machine)" "$(u states)" "$(u live_states)" \
  "$wall" "$((rss_kb / 1024))" "$(awk -v b="$(u table_bytes)" 'BEGIN { print b / 1048576 }')"
echo "explore $(u explore_seconds) s, solve $(u solve_seconds) s, table $(u table_seconds) s;" \
  "$(u edges) transitions; $(u ruled_dead) successors dead by a bound of the goal (not stored);" \
  "$(u merged) successors fell on a cell held by a different state"
awk -v a="$j0" -v b="$optimum" 'BEGIN { d = a - b; if (d < 0) d = -d;
  printf "initial cost to go %.10f, A* optimum %.10f, difference %.3g\n", a, b, d }'

# 3. The closed loop: the initial state and the sampled starts.
"$validate" "$domain" "$problem" $lib --policy "$out/table.pol" --starts "$out/samples.jsonl" \
  --json "$out/closed_loop.json" >"$out/closed_loop.txt" 2>&1
tail -1 "$out/closed_loop.txt"
jq -r '[.runs[] | select(.in_table and .table_says_plan and .goal_reached)
        | ((.cost - .table_cost_to_go) / (if .table_cost_to_go > 1 then .table_cost_to_go else 1 end))
        | if . < 0 then -. else . end] | "largest relative cost difference where the goal was reached: \(max)"' \
  "$out/closed_loop.json"
jq -r '"lookups across a cell border: \([.runs[].neighbour_lookups] | add); largest offset from a cell centre: \([.runs[].max_offset_cells] | max) of a cell"' \
  "$out/closed_loop.json"
jq -r '.runs[] | select(.agrees | not) | "  disagrees: \(.start): \(.outcome) \(.message)"' "$out/closed_loop.json" | head -5

# 4. Blind A* from a sample of the starts: every "no plan" must be one, and
#    a cost to go must be the optimum.
check() {  # $1 = jq filter selecting runs, $2 = label
  local agree=0 total=0 i=0
  jq -c "[.runs[] | select($1)] | .[:$blind][] | .start_state" "$out/closed_loop.json" >"$out/blind_$2.jsonl"
  while read -r state; do
    i=$((i + 1))
    echo "$state" >"$out/blind_$2_$i.json"
    if timeout 900 "$planner" "$domain" "$problem" $lib --policy "$out/table.pol" --state "$out/blind_$2_$i.json" \
         --verify >"$out/blind_$2_$i.txt" 2>&1; then agree=$((agree + 1)); fi
    total=$((total + 1))
  done <"$out/blind_$2.jsonl"
  echo "blind A* from $total starts where the table says $2: $agree agree"
}
check '.in_table and (.table_says_plan | not) and .start != "initial state"' "no-plan"
check '.in_table and .table_says_plan and .start != "initial state"' "a-plan"

# 5. Exact random perturbations of the nominal run: how many the table holds.
"$validate" "$domain" "$problem" $lib --policy "$out/table.pol" --random 200 --seed 7 --perturb-at random \
  --perturb-range "$range" --json "$out/random.json" >"$out/random.txt" 2>&1
echo "exact random perturbations: $(tail -1 "$out/random.txt")"

echo
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'),"\
  "$(free -g | awk '/Mem:/ {print $2}') GB; load average now $(cut -d' ' -f1-3 /proc/loadavg) (shared)"
