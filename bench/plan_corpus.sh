#!/usr/bin/env bash
# Runs the planner on the PDDL+ (and continuous-durative) problems of the
# benchmark corpus (../shared/benchmarks), validates every plan it writes with
# our validator, and prints a table: folder, problem, search mode, status,
# time, states expanded, cost, validity.
#
#   bench/plan_corpus.sh [TIME_LIMIT=60]
#
# Environment:
#   BUILD=DIR     build directory holding planner/planner and validator/validate
#                 (default: build-bench, else build)
#   CORPUS=DIR    the corpus (default ../shared/benchmarks)
#   PER_FOLDER=N  how many of each folder's smallest problems to run (default 1)
#   OUT=DIR       where plans, JSON statistics and logs go (default a temp dir)
#   ONLY=REGEX    run only the folders whose label matches REGEX
#   PLANNER_FLAGS="..."  extra planner options for every run
#
# Each problem runs with the default search (anytime: A*, with a greedy
# first plan when A* takes more than a second; MODE=astar runs --optimal,
# MODE=gbfs --satisficing). `timeout` guards each run at TIME_LIMIT + 30 s
# in case the planner does not stop itself. Which problems: corpus_list.sh.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-60}
corpus=${CORPUS:-$root/../shared/benchmarks}
per_folder=${PER_FOLDER:-1}
only=${ONLY:-.}
out=${OUT:-$(mktemp -d /tmp/plan_corpus.XXXXXX)}
mkdir -p "$out"
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }

# shellcheck source=bench/corpus_list.sh
source "$(dirname "$0")/corpus_list.sh"

status_name() {
  case $1 in
    0) echo solved ;; 3) echo bad-input ;; 4) echo unsolvable ;; 5) echo time ;;
    6) echo memory ;; 7) echo invalid ;; 124) echo time ;; *) echo "exit-$1" ;;
  esac
}

# jq over the last search round of a --json file; "-" when absent.
json_stat() { jq -r "(.rounds | last | $2) // \"-\"" "$1" 2>/dev/null || echo -; }

mode=${MODE:-anytime}
case $mode in astar) mode_flags=(--optimal) ;; gbfs) mode_flags=(--satisficing) ;; *) mode_flags=() ;; esac
attempted=0 solved=0 valid=0
printf '%-32s %-34s %-7s %-10s %8s %8s %10s %9s %12s %-9s\n' folder problem mode status time_s first_s expanded B/state cost validity
while IFS=$'\t' read -r label dom prob; do
  attempted=$((attempted + 1))
  base=$out/${label//[()]/_}__$(basename "$prob" .pddl)
  rm -f "$base.plan" "$base.json"
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # PLANNER_FLAGS is a list of words
  timeout $((limit + 30)) "$planner" "$dom" "$prob" ${PLANNER_FLAGS:-} --time-limit "$limit" --memory-limit 4000 \
    "${mode_flags[@]}" --json "$base.json" --plan-out "$base.plan" >"$base.out" 2>"$base.err"
  rc=$?
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  exp=$(json_stat "$base.json" .expanded)
  first=$(json_stat "$base.json" .first_plan_seconds)
  [ "$first" != - ] && first=$(printf '%.2f' "$first")
  bytes=$(jq -r '.rounds | last | if (.stored // 0) > 0 then (.registry_bytes / .stored | floor) else "-" end' \
    "$base.json" 2>/dev/null || echo -)
  cost=$(json_stat "$base.json" .cost)
  val=-
  if [ -s "$base.plan" ] && { [ $rc -eq 0 ] || [ $rc -eq 7 ]; }; then
    "$validate" "$dom" "$prob" "$base.plan" >"$base.val" 2>&1
    vrc=$?
    case $vrc in 0) val=valid ;; 7) val=INVALID ;; 3) val=bad-input ;; *) val="exit-$vrc" ;; esac
  fi
  printf '%-32s %-34s %-7s %-10s %8s %8s %10s %9s %12s %-9s\n' "$label" "$(basename "$prob")" "$mode" \
    "$(status_name $rc)" "$secs" "$first" "$exp" "$bytes" "$cost" "$val"
  [ $rc -eq 0 ] && solved=$((solved + 1))
  [ "$val" = valid ] && valid=$((valid + 1))
done < <(corpus_problems "$corpus" "$per_folder" "$only")
echo
echo "solved $solved / attempted $attempted (time limit ${limit} s per run); plans valid by our validator: $valid"
echo "plans, JSON statistics and planner logs: $out"
