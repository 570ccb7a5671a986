#!/usr/bin/env bash
# Parses every domain/problem pair of the benchmark corpus (../shared/benchmarks)
# and prints how many files parsed cleanly, with warnings, or failed (with
# the first error of each failure).
#
#   bench/parse_corpus.sh [PARSER] [CORPUS]
#
# PARSER defaults to build/parser/pddl_parse (exit 0 = read, 3 = bad input).
# Pairing: a problem goes with the domain file of its folder whose
# (define (domain X)) matches the problem's (:domain X); when no name
# matches (common in the corpus), with the folder's only domain file, or
# the domain file in the same or nearest parent directory. A file that holds
# both a domain and a problem is parsed on its own.
#
# Every rejected run is listed with its first error. With RUN=1, every
# accepted pair is also handed to the planner (PLANNER, default
# build/planner/planner) with --time-limit RUN_LIMIT (default 10 s, the whole
# run from parsing on) (and --allow-initial-events when
# the problem enables an event initially): the pair counts as runnable when
# grounding succeeds and the search runs (it expands a state, or proves that
# there is no plan); the others are listed. A lone domain file is not run.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
parser=${1:-$root/build/parser/pddl_parse}
corpus=${2:-$root/../shared/benchmarks}
[ -x "$parser" ] || { echo "no parser at $parser (build target pddl_parse)" >&2; exit 2; }
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }

# kind[F] = domain / problem / both; dname[F] = its domain name; pdom[F] = its (:domain X).
# One awk pass over the whole corpus (comments dropped, case folded).
declare -A kind=() dname=() pdom=()
while IFS=$'\t' read -r f k d q; do
  kind[$f]=$k; dname[$f]=$d; pdom[$f]=$q
done < <(find "$corpus" -name '*.pddl' -print0 | xargs -0 awk '
  function flush(  t, s, d, q, p) {
    if (f == "") return
    t = text; d = ""; q = ""; p = 0
    gsub(/\( +/, "(", t)
    if (match(t, /\(domain +[^ )]+/)) { s = substr(t, RSTART, RLENGTH); sub(/\(domain +/, "", s); d = s }
    if (match(t, /\(:domain +[^ )]+/)) { s = substr(t, RSTART, RLENGTH); sub(/\(:domain +/, "", s); q = s }
    if (t ~ /\(problem /) p = 1
    print f "\t" (d != "" && p ? "both" : d != "" ? "domain" : p ? "problem" : "none") "\t" d "\t" q
  }
  FNR == 1 { flush(); f = FILENAME; text = "" }
  { line = tolower($0); sub(/;.*/, "", line); gsub(/[\r\t]/, " ", line); text = text " " line }
  END { flush() }')

ok=0 warned=0 failed=0 files=0 pairs=0 pairs_ok=0
failures=() rejected=() unrunnable=()
declare -A seen=() ran=()
planner=${PLANNER:-$root/build/planner/planner}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

runnable() {  # runnable FILE... : does the planner ground it and search?
  local rc expanded flag=""
  [ $# -eq 1 ] && [ "${kind[$1]:-}" = domain ] && return  # a domain alone: nothing to plan
  for attempt in 1 2; do
    timeout 120 "$planner" "$@" $flag --time-limit "${RUN_LIMIT:-10}" --memory-limit 2000 --quiet --json "$work/run.json" \
      >/dev/null 2>"$work/run.err"
    rc=$?
    # VAL rejects a problem with an event enabled initially; ENHSP fires it.
    if [ $rc -eq 4 ] && grep -q "event enabled in the initial state" "$work/run.err" && [ -z "$flag" ]; then
      flag=--allow-initial-events
      ran[initial_events]=$((${ran[initial_events]:-0} + 1))
      continue
    fi
    break
  done
  expanded=$(jq -r '[.rounds[]?.expanded] | max // 0' "$work/run.json" 2>/dev/null || echo 0)
  rm -f "$work/run.json"
  # Runnable: the search ran (a state expanded, or it proved there is no plan).
  if { [ $rc -eq 4 ] && ! grep -q "initial state is invalid" "$work/run.err"; } ||
     { [[ $rc =~ ^(0|4|5|6|7)$ ]] && [ "${expanded:-0}" -ge 1 ]; }; then
    ran[ok]=$((${ran[ok]:-0} + 1))
    return
  fi
  ran[no]=$((${ran[no]:-0} + 1))
  unrunnable+=("$* $flag: exit $rc, expanded ${expanded:-0}: $(grep -m1 -E 'error|planner:' "$work/run.err" | cut -c1-160)")
}

run() {  # run FILE... ; counts each file once, by its first error or warning
  local out rc f line first status
  out=$("$parser" "$@" 2>&1); rc=$?
  pairs=$((pairs + 1))
  if [ $rc -eq 0 ]; then
    pairs_ok=$((pairs_ok + 1))
    [ "${RUN:-0}" = 1 ] && runnable "$@"
  else
    rejected+=("$*: $(grep -m1 ': error: ' <<<"$out" | sed "s|^$corpus/||")")
  fi
  for f in "$@"; do
    [ -n "${seen[$f]:-}" ] && continue
    seen[$f]=1; files=$((files + 1)); first="" status=ok
    while IFS= read -r line; do
      [[ $line == "$f:"* ]] || continue
      if [[ $line == *": error: "* ]]; then status=failed; first=$line; break; fi
      [[ $line == *": warning: "* ]] && status=warned
    done <<<"$out"
    case $status in
      failed) failed=$((failed + 1)); failures+=("$first") ;;
      warned) warned=$((warned + 1)) ;;
      *) ok=$((ok + 1)) ;;
    esac
  done
  if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then failures+=("$*: parser exited with $rc"); fi
  return 0
}

while IFS= read -r folder; do
  mapfile -t all < <(find "$folder" -name '*.pddl' | sort)
  domains=() problems=()
  for f in "${all[@]}"; do
    case ${kind[$f]:-} in
      both) run "$f" ;;
      domain) domains+=("$f") ;;
      problem) problems+=("$f") ;;
    esac
  done
  for p in "${problems[@]}"; do
    match=""
    for d in "${domains[@]}"; do [ "${dname[$d]}" = "${pdom[$p]}" ] && match=$d; done
    if [ -z "$match" ]; then  # nearest domain file up the tree from the problem
      dir=$(dirname "$p")
      while [ -z "$match" ] && [ "${#dir}" -ge "${#folder}" ]; do
        for d in "${domains[@]}"; do [ "$(dirname "$d")" = "$dir" ] && match=$d && break; done
        dir=$(dirname "$dir")
      done
    fi
    [ -z "$match" ] && [ ${#domains[@]} -ge 1 ] && match=${domains[0]}
    if [ -n "$match" ]; then run "$match" "$p"; else run "$p"; fi
  done
  for d in "${domains[@]}"; do [ -z "${seen[$d]:-}" ] && run "$d"; done
done < <(find "$corpus" -mindepth 1 -maxdepth 1 -type d | sort)

echo "runs (pairs, lone files): $pairs, accepted: $pairs_ok; files: $files; parsed OK: $ok; with warnings: $warned; failed: $failed"
for f in "${failures[@]}"; do echo "  $f"; done
echo "rejected runs: ${#rejected[@]}"
for f in "${rejected[@]}"; do echo "  ${f//$corpus\//}"; done
if [ "${RUN:-0}" = 1 ]; then
  echo "planner runs (ground + search): ok ${ran[ok]:-0} (${ran[initial_events]:-0} of them with --allow-initial-events), not ${ran[no]:-0}"
  for f in "${unrunnable[@]}"; do echo "  ${f//$corpus\//}"; done
fi
[ $failed -eq 0 ]
