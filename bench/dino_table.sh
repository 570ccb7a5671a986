#!/usr/bin/env bash
# DiNo's Table 1 (Piotrowski et al., IJCAI 2016) on the shared series: every
# problem of linear generator (20), non-linear generator (10), solar rover
# (20), non-linear solar rover (20), powered descent (20), car (10) and the
# planetary lander (1), planned at dt 1 and checked by our validator and,
# when ../shared/peers/val is present, by VAL.
#
#   bench/dino_table.sh [TIME_LIMIT=60]
#
# Environment: BUILD, CORPUS (default ../shared/benchmarks), OUT (plans,
# JSON, logs; default a temp dir), ONLY=REGEX (series), PLANNER_FLAGS.
# Prints one row per problem (status, time, states, cost, our verdict,
# VAL's) and a summary per series beside DiNo's published coverage and
# time range (2016, 8-core i7; DiNo's per-problem times are not published
# beyond the range, so a row can only be compared with the range).
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-60}
corpus=${CORPUS:-$root/../shared/benchmarks}
only=${ONLY:-.}
out=${OUT:-$(mktemp -d /tmp/dino_table.XXXXXX)}
val=$root/../shared/peers/val/validate-val
mkdir -p "$out"
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }
[ -x "$val" ] || { echo "VAL not found at $val: the VAL column says 'absent'" >&2; val=""; }

# series  folder  domain  problem-glob  DiNo-coverage  DiNo-times
series=(
  "linear-generator linear-generator--dino generator.pddl prob*.pddl 20/20 0.34-4.26"
  "nonlinear-generator nonlinear-generator--dino generator.pddl prob*.pddl 5/10 0.78-1051.84"
  "solar-rover solar-rover--dino solarrover.pddl prob*.pddl 20/20 0.70-6.02"
  "nonlinear-solar-rover nonlinear-solar-rover--dino solarrover.pddl prob*.pddl 20/20 1.10-117.48"
  "powered-descent powered-descent-1d--dino descent.pddl prob_earth*.pddl 18/20 -"
  "car car--dino car.pddl prob*.pddl 10/10 1.74-19.50"
  "planetary-lander planetary-lander--upmurphi planetary_lander.pddl planetary_lander_problem.pddl - -"
)

status_name() {
  case $1 in 0) echo solved ;; 3) echo bad-input ;; 4) echo unsolvable ;; 5) echo time ;; 6) echo memory ;;
    7) echo invalid ;; 124) echo killed ;; *) echo "exit-$1" ;; esac
}
val_verdict() {  # val_verdict DOMAIN PROBLEM PLAN
  [ -n "$val" ] || { echo absent; return; }
  local text
  text=$(timeout 60 "$val" "$1" "$2" "$3" 2>&1)
  if grep -q "Plan valid" <<<"$text"; then echo ok
  elif grep -q "not handled" <<<"$text"; then echo cannot-handle
  elif grep -q "Problem in domain definition\|Bad plan description\|Errors:" <<<"$text"; then echo cannot-read
  elif grep -q "Plan failed\|Goal not satisfied\|Plan invalid" <<<"$text"; then echo rejects
  else echo "?"; fi
}

printf '%-22s %-28s %-8s %8s %8s %-7s %9s %10s %-7s %-11s\n' series problem status time_s first_s optimal \
  expanded cost ours VAL
summary=()
for e in "${series[@]}"; do
  read -r name folder dom glob dino_cov dino_times <<<"$e"
  [[ $name =~ $only ]] || continue
  dir=$corpus/$folder
  solved=0 total=0 valid=0 val_ok=0 times=()
  for p in $dir/$glob; do
    [ -f "$p" ] || continue
    [[ $(basename "$p") == *_plan.pddl ]] && continue
    total=$((total + 1))
    base=$out/${name}__$(basename "$p" .pddl)
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086  # PLANNER_FLAGS is a word list
    timeout $((limit + 30)) "$planner" "$dir/$dom" "$p" ${PLANNER_FLAGS:-} --time-limit "$limit" \
      --memory-limit 6000 --json "$base.json" --plan-out "$base.plan" >"$base.out" 2>"$base.err"
    rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    exp=$(jq -r '(.rounds | last | .expanded) // "-"' "$base.json" 2>/dev/null || echo -)
    first=$(jq -r '(.rounds | last | .first_plan_seconds) // "-"' "$base.json" 2>/dev/null || echo -)
    [ "$first" != - ] && first=$(printf '%.2f' "$first")
    opt=$(jq -r '(.rounds | last | .optimal) // "-"' "$base.json" 2>/dev/null || echo -)
    cost=$(jq -r '(.rounds | last | .cost) // "-"' "$base.json" 2>/dev/null || echo -)
    ours=- theirs=-
    if [ $rc -eq 0 ] && [ -s "$base.plan" ]; then
      solved=$((solved + 1))
      # Time to the first plan (the anytime search's greedy plan, else the
      # whole run): what DiNo's table reports is the time to its plan.
      if [ "$first" != - ]; then times+=("$first"); else times+=("$secs"); fi
      "$validate" "$dir/$dom" "$p" "$base.plan" >"$base.val" 2>&1 && ours=valid || ours=INVALID
      [ "$ours" = valid ] && valid=$((valid + 1))
      theirs=$(val_verdict "$dir/$dom" "$p" "$base.plan")
      [ "$theirs" = ok ] && val_ok=$((val_ok + 1))
    fi
    printf '%-22s %-28s %-8s %8s %8s %-7s %9s %10s %-7s %-11s\n' "$name" "$(basename "$p")" "$(status_name $rc)" \
      "$secs" "$first" "$opt" "$exp" "$cost" "$ours" "$theirs"
  done
  range=-
  if [ ${#times[@]} -gt 0 ]; then
    range=$(printf '%s\n' "${times[@]}" | sort -g | awk 'NR==1{lo=$1} {hi=$1} END{printf "%.2f-%.2f", lo, hi}')
  fi
  summary+=("$(printf '%-22s %7s %7s %12s %7s %9s %14s' "$name" "$solved/$total" "$valid" "$range" "$val_ok" \
    "$dino_cov" "$dino_times")")
done
echo
printf '%-22s %7s %7s %12s %7s %9s %14s\n' series solved valid ours_s VAL_ok DiNo DiNo_s
printf '%s\n' "${summary[@]}"
echo
echo "time_s: wall clock of the whole planner run (parse, ground, search to the proven optimum or the limit, check);"
echo "first_s: search time to the first plan (anytime); ours_s ranges over first_s (else time_s); limit ${limit} s"
echo "plans, JSON statistics and logs: $out"
