#!/usr/bin/env bash
# Runs the planner on the rover family (problems/rover-*.pddl) and prints, per
# problem: exit status, states expanded and generated, search time, peak
# memory, plan cost, plan duration and validity (our validator), with the
# paper's UPMurphi figures and a blind uniform-cost search (whose cost must
# equal A*'s: the known column) beside the base problem, and whether the outcome
# agrees with problems/known-answers.tsv (ok; above: a plan not proven
# optimal that costs more than the known optimum; limit: stopped with no
# plan; DIFFERS; or - when the table has no row); then a scaling table
# (journey length against time and memory) and the machine it ran on.
#
#   bench/rover_family.sh [TIME_LIMIT=600]
#
# Environment:
#   BUILD=DIR   build directory with planner/planner and validator/validate
#               (default: build-bench, else build)
#   RUNS=N      how often the base problem runs when one run takes < 180 s
#               (default 3); the table shows the median of the runs
#   OUT=DIR     where plans, JSON statistics and logs go (default a temp dir)
#   ONLY=REGEX  run only the problems whose file name matches REGEX
#   PLANNER_FLAGS="..."  extra planner options (e.g. --heuristic trr, --bound 0.05,
#               --threads 2: the gap_% and threads columns show their effect)
#   MEMORY_MB=N  the planner's --memory-limit (default 16000)
#
# The scaling data also goes to OUT/scaling.csv, and bench/scaling_svg.sh
# plots it (search time and peak memory against journey length) as
# OUT/scaling.svg.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-600}
runs=${RUNS:-3}
only=${ONLY:-.}
out=${OUT:-$(mktemp -d /tmp/rover_family.XXXXXX)}
mkdir -p "$out"
domain=$root/domains/rover-domain.pddl

status_name() {
  case $1 in
    0) echo solved ;; 3) echo bad-input ;; 4) echo no-plan ;; 5) echo time-limit ;;
    6) echo memory ;; 7) echo invalid ;; 124) echo killed ;; *) echo "exit-$1" ;;
  esac
}
# A field of the last search round of a --json file; "-" when absent.
json_stat() { jq -r "(.rounds | last | $2) // \"-\"" "$1" 2>/dev/null || echo -; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }
# The problem's journey in metres: (d-final) is in cm.
journey() { sed -n 's/.*(= *(d-final) *\([0-9.]*\)).*/\1/p' "$1" | awk '{ printf "%g", $1 / 100 }'; }

# run_one PROBLEM TAG -> sets rc and writes $out/TAG.{json,plan,err,val}
run_one() {
  local p=$1 tag=$2
  rm -f "$out/$tag.json" "$out/$tag.plan"
  # shellcheck disable=SC2086  # PLANNER_FLAGS is a list of words
  timeout $((limit + 60)) "$planner" "$domain" "$p" ${PLANNER_FLAGS:-} --time-limit "$limit" --memory-limit "${MEMORY_MB:-16000}" \
    --json "$out/$tag.json" --plan-out "$out/$tag.plan" >"$out/$tag.out" 2>"$out/$tag.err"
  rc=$?
}

printf '%-26s %-10s %4s %10s %10s %9s %9s %10s %8s %-8s %-7s %7s %7s\n' problem status runs expanded generated \
  search_s peak_MB cost duration validity known gap_% threads
echo "problem,journey_m,status,search_s,peak_mb,expanded,gap_pct,threads" >"$out/scaling.csv"
scaling=()
declare -A seen=()
for p in "$root"/problems/rover-problem.pddl "$root"/problems/rover-*.pddl; do
  name=$(basename "$p" .pddl)
  [ -n "${seen[$name]:-}" ] && continue
  seen[$name]=1
  [[ $name =~ $only ]] || continue
  n=1
  run_one "$p" "$name.1"
  first_rc=$rc
  secs=$(json_stat "$out/$name.1.json" .search_seconds)
  if [ "$name" = rover-problem ] && [ $rc -eq 0 ] && awk -v s="$secs" 'BEGIN { exit !(s < 180) }'; then
    for i in $(seq 2 "$runs"); do run_one "$p" "$name.$i"; n=$i; done
  fi
  # Medians over the runs for time and memory; the counts are deterministic.
  s_med=$(for i in $(seq 1 $n); do json_stat "$out/$name.$i.json" .search_seconds; done | median)
  m_med=$(for i in $(seq 1 $n); do json_stat "$out/$name.$i.json" .peak_rss_kb; done | median)
  [ "$m_med" != - ] && m_med=$(awk -v k="$m_med" 'BEGIN { printf "%.0f", k / 1024 }')
  j=$out/$name.1.json
  exp=$(json_stat "$j" .expanded)
  gen=$(json_stat "$j" .generated)
  cost=$(json_stat "$j" .cost)
  dur=$(json_stat "$j" .end_time)
  [ "$cost" != - ] && cost=$(printf '%.3f' "$cost")
  [ "$dur" != - ] && dur=$(printf '%.3f' "$dur")
  [ "$s_med" != - ] && s_med=$(printf '%.2f' "$s_med")
  val=-
  if [ -s "$out/$name.1.plan" ]; then
    "$validate" "$domain" "$p" "$out/$name.1.plan" >"$out/$name.1.val" 2>&1
    case $? in 0) val=valid ;; 7) val=INVALID ;; *) val=error ;; esac
  fi
  # Against the table of known answers: same exit code and, where it
  # gives one, the same optimal cost to a relative 1e-6.
  known=-
  row=$(awk -F '\t' -v p="$name.pddl" '$1 == p' "$root/problems/known-answers.tsv")
  if [ -n "$row" ]; then
    IFS=$'\t' read -r _ want_rc want_cost _ _ <<<"$row"
    known=ok
    [ "$first_rc" = "$want_rc" ] || known=DIFFERS
    case $first_rc in 5|6) known=limit ;; esac  # stopped with no plan: no answer to compare
    if [ "$want_cost" != - ] && [ "$(json_stat "$j" .optimal)" != true ] && [ "$first_rc" = 0 ]; then
      # A plan not proven optimal (a limit, or --bound W > 0): it may cost
      # more than the optimum ("above"), never less.
      awk -v c="$(json_stat "$j" .cost)" -v e="$want_cost" 'BEGIN { exit !(c >= e * (1 - 1e-6)) }' &&
        known=above || known=DIFFERS
    elif [ "$want_cost" != - ]; then
      awk -v c="$(json_stat "$j" .cost)" -v e="$want_cost" \
        'BEGIN { d = c - e; if (d < 0) d = -d; exit !(d <= 1e-6 * e) }' || known=DIFFERS
    fi
  fi
  # The proven gap (--bound, or a search stopped with a plan); 0 when optimal.
  gap=$(json_stat "$j" .gap)
  [ "$(json_stat "$j" .optimal)" = true ] && gap=0
  [ "$gap" != - ] && gap=$(awk -v g="$gap" 'BEGIN { printf "%.2f", 100 * g }')
  printf '%-26s %-10s %4s %10s %10s %9s %9s %10s %8s %-8s %-7s %7s %7s\n' "$name" "$(status_name $first_rc)" "$n" \
    "$exp" "$gen" "$s_med" "$m_med" "$cost" "$dur" "$val" "$known" "$gap" "$(json_stat "$j" .threads)"
  if [ "$name" = rover-problem ]; then
    # Blind uniform-cost search on the same model: its cost must equal A*'s.
    PLANNER_FLAGS="${PLANNER_FLAGS:-} --heuristic blind" run_one "$p" "$name.blind"
    bj=$out/$name.blind.json
    bcost=$(json_stat "$bj" .cost)
    same=DIFFERS
    awk -v a="$bcost" -v b="$(json_stat "$j" .cost)" 'BEGIN { exit !(a == b) }' && same=ok
    [ "$bcost" != - ] && bcost=$(printf '%.3f' "$bcost")
    printf '%-26s %-10s %4s %10s %10s %9s %9s %10s %8s %-8s %-7s\n' "  same, blind search" \
      "$(status_name $rc)" 1 "$(json_stat "$bj" .expanded)" "$(json_stat "$bj" .generated)" \
      "$(printf '%.2f' "$(json_stat "$bj" .search_seconds)")" \
      "$(awk -v k="$(json_stat "$bj" .peak_rss_kb)" 'BEGIN { printf "%.0f", k / 1024 }')" "$bcost" - - "$same"
    printf '%-26s %-10s %4s %10s %10s %9s %9s\n' "  UPMurphi (paper)" solved 1 "939,477*" - 2257 500
  fi
  case $name in rover-problem|rover-[0-9]*m)
    scaling+=("$(journey "$p") $name $(status_name $first_rc) $s_med $m_med $exp $gap")
    echo "$name,$(journey "$p"),$(status_name $first_rc),$s_med,$m_med,$exp,$gap,$(json_stat "$j" .threads)" >>"$out/scaling.csv" ;;
  esac
done
echo "  * UPMurphi's figure is the number of reachable states it stored, not states expanded by A*."
echo "  time and memory: median of the runs; counts, cost and duration from the first run"
echo "  time limit ${limit} s per run (status time-limit = not finished within it)"

echo
echo "Scaling with journey length"
printf '%-10s %-16s %-10s %9s %9s %10s %7s\n' journey_m problem status search_s peak_MB expanded gap_%
printf '%s\n' "${scaling[@]}" | sort -g | while read -r len name st s m e g; do
  printf '%-10s %-16s %-10s %9s %9s %10s %7s\n' "$len" "$name" "$st" "$s" "$m" "$e" "$g"
done
"$root/bench/scaling_svg.sh" "$out/scaling.csv" >"$out/scaling.svg" && echo "plot: $out/scaling.svg"

echo
echo "Machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)," \
  "$(awk '/MemTotal/ { printf "%.1f GB", $2 / 1048576 }' /proc/meminfo) memory"
echo "plans, JSON statistics and planner logs: $out"
