#!/usr/bin/env bash
# End-to-end checks of the planner and validator executables, run by ctest
# (see CMakeLists.txt). Each check is a separate ctest test:
#
#   integration.sh PLANNER VALIDATE SOURCE_DIR WORK_DIR CHECK
#
# CHECK is one of
#   tank        plan the small tank task of data/ end to end: the planner
#               exits 0 with a plan of cost target/rate (read from the problem
#               file), `validate` accepts the plan (exit 0) and rejects a copy
#               closed one second early (exit 7)
#   parse       `planner --parse-only` on the rover exits 0 and prints the
#               summary line naming domain and problem
#   known:P     the rover domain with problems/P as problems/known-answers.tsv
#               says: the exit code, the optimal cost (relative 1e-6), the
#               message; a plan it writes must pass `validate`
set -u
planner=$1 validate=$2 src=$3 work=$4 check=$5
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

case $check in
tank)
  dom=$src/tests/integration/data/tank-domain.pddl
  prob=$src/tests/integration/data/tank-problem.pddl
  plan=$work/tank.plan
  rm -f "$plan" "$work/tank.json"
  "$planner" "$dom" "$prob" --quiet --plan-out "$plan" --json "$work/tank.json" >"$work/tank.out"
  rc=$?
  [ $rc -eq 0 ] || fail "planner exited with $rc on the tank task"
  [ -s "$plan" ] || fail "no plan written to $plan"
  grep -q '(open-valve)' "$plan" && grep -q '(close-valve)' "$plan" || fail "plan lacks open/close: $(cat "$plan")"
  # The fastest plan closes at target / rate; the metric is total-time.
  value() { sed -n "s/.*(= *($1) *\([0-9.]*\)).*/\1/p" "$prob"; }
  expected=$(awk -v t="$(value target)" -v r="$(value rate)" 'BEGIN { print t / r }')
  cost=$(jq -r '.rounds | last | .cost' "$work/tank.json")
  awk -v c="$cost" -v e="$expected" 'BEGIN { exit !(c - e < 1e-6 && e - c < 1e-6) }' ||
    fail "cost $cost, expected $expected (target / rate)"
  "$validate" "$dom" "$prob" "$plan" >"$work/tank.val" 2>&1
  rc=$?
  [ $rc -eq 0 ] || fail "validate exited with $rc on the planner's plan: $(cat "$work/tank.val")"
  # The same plan with the valve closed a second early must be rejected.
  awk '/close-valve/ { split($0, p, ":"); printf "%.3f:%s\n", p[1] - 1, substr($0, index($0, ":") + 1); next } { print }' \
    "$plan" >"$work/tank-early.plan"
  "$validate" "$dom" "$prob" "$work/tank-early.plan" >"$work/tank-early.val" 2>&1
  rc=$?
  [ $rc -eq 7 ] || fail "validate exited with $rc on a plan that closes too early (expected 7)"
  echo "tank: cost $cost = target/rate, plan valid, early plan rejected"
  ;;
parse)
  out=$("$planner" --parse-only "$src/domains/rover-domain.pddl" "$src/problems/rover-problem.pddl" 2>&1)
  rc=$?
  [ $rc -eq 0 ] || fail "--parse-only exited with $rc: $out"
  grep -q '^domain rover, problem rover-base: .*actions.*processes.*events' <<<"$out" ||
    fail "no summary line in: $out"
  echo "$out"
  ;;
known:*)
  problem=${check#known:}
  row=$(awk -F '\t' -v p="$problem" '$1 == p' "$src/problems/known-answers.tsv")
  [ -n "$row" ] || fail "$problem is not in problems/known-answers.tsv"
  IFS=$'\t' read -r _ want_rc want_cost expect _ <<<"$row"
  dom=$src/domains/rover-domain.pddl
  prob=$src/problems/$problem
  rm -f "$work/plan" "$work/stats.json"
  start=$(date +%s)
  "$planner" "$dom" "$prob" --time-limit 60 --json "$work/stats.json" --plan-out "$work/plan" \
    >"$work/out" 2>"$work/err"
  rc=$?
  secs=$(($(date +%s) - start))
  [ "$rc" -eq "$want_rc" ] || fail "$problem: exit $rc after ${secs} s, expected $want_rc: $(tail -3 "$work/err")"
  if [ "$expect" != "-" ]; then
    grep -q -- "$expect" "$work/err" || fail "$problem: stderr does not mention '$expect': $(tail -3 "$work/err")"
  fi
  if [ "$want_cost" != "-" ]; then
    cost=$(jq -r '.rounds | last | .cost' "$work/stats.json")
    awk -v c="$cost" -v e="$want_cost" 'BEGIN { d = c - e; if (d < 0) d = -d; exit !(d <= 1e-6 * e) }' ||
      fail "$problem: cost $cost, known optimum $want_cost"
    "$validate" "$dom" "$prob" "$work/plan" >"$work/val" 2>&1 ||
      fail "$problem: validate rejects the plan: $(tail -3 "$work/val")"
  fi
  echo "$problem: exit $rc, cost ${cost:--} after ${secs} s, as known"
  ;;
*) fail "unknown check $check" ;;
esac
