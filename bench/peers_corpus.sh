#!/usr/bin/env bash
# Our planner beside ENHSP-20 on the problems of plan_corpus.sh (one run
# after another, the same time limit, dt 1 for both), when ../shared/peers is
# present; without it the script says so and stops.
#
#   bench/peers_corpus.sh [TIME_LIMIT=30]
#
# Environment: BUILD, CORPUS, PER_FOLDER (default 1), ONLY, OUT, ENHSP_MODES
# (default "sat-hmrp opt-blind").
#
# Ours: the default anytime search; a plan counts when `validate` accepts it
# (VAL's reading). ENHSP: each preset; a plan counts when `validate` accepts
# it in ENHSP's own reading (--ordering sequential --end-time
# --allow-initial-events), the most lenient fair check. ENHSP's times include
# its JVM start (0.3-0.5 s), as a user sees them. The summary gives both
# coverages and, on the problems both solve, the median times and their
# ratio.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-30}
corpus=${CORPUS:-$root/../shared/benchmarks}
per_folder=${PER_FOLDER:-1}
only=${ONLY:-.}
out=${OUT:-$(mktemp -d /tmp/peers_corpus.XXXXXX)}
enhsp=$root/../shared/peers/enhsp/enhsp
modes=${ENHSP_MODES:-sat-hmrp opt-blind}
mkdir -p "$out"
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }
[ -x "$enhsp" ] || { echo "ENHSP not found at $enhsp: nothing to compare with (skipped)" >&2; exit 0; }
# shellcheck source=bench/corpus_list.sh
source "$(dirname "$0")/corpus_list.sh"

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

run_ours() {  # run_ours DOMAIN PROBLEM BASE -> prints "status time"
  local t0 t1 rc
  t0=$(date +%s.%N)
  timeout $((limit + 30)) "$planner" "$1" "$2" --time-limit "$limit" --memory-limit 6000 --quiet \
    --plan-out "$3.plan" >/dev/null 2>"$3.err"
  rc=$?
  t1=$(date +%s.%N)
  if [ $rc -eq 0 ] && "$validate" "$1" "$2" "$3.plan" >/dev/null 2>&1; then echo "holds $(elapsed "$t0" "$t1")"
  elif [ $rc -eq 0 ]; then echo "fails $(elapsed "$t0" "$t1")"
  else echo "exit-$rc $(elapsed "$t0" "$t1")"; fi
}

run_enhsp() {  # run_enhsp MODE DOMAIN PROBLEM BASE -> prints "status time"
  local t0 t1 rc
  rm -f "$4.plan"
  t0=$(date +%s.%N)
  timeout "$limit" "$enhsp" "$2" "$3" -planner "$1" -dp 1 -de 1 -sp "$4.plan" >"$4.out" 2>&1
  rc=$?
  t1=$(date +%s.%N)
  if [ $rc -eq 124 ]; then echo "time $(elapsed "$t0" "$t1")"
  elif [ ! -s "$4.plan" ]; then
    if grep -qi "error\|exception" "$4.out"; then echo "cannot-read $(elapsed "$t0" "$t1")"
    else echo "no-plan $(elapsed "$t0" "$t1")"; fi
  elif "$validate" "$2" "$3" "$4.plan" --ordering sequential --end-time --allow-initial-events >/dev/null 2>&1; then
    echo "holds $(elapsed "$t0" "$t1")"
  else echo "fails $(elapsed "$t0" "$t1")"; fi
}

header=$(printf '%-32s %-30s %-16s' folder problem ours)
for m in $modes; do header+=$(printf ' %-16s' "enhsp-$m"); done
echo "$header"
rows=$out/rows.tsv
: >"$rows"
while IFS=$'\t' read -r label dom prob; do
  base=$out/${label//[()]/_}__$(basename "$prob" .pddl)
  read -r ours_status ours_time <<<"$(run_ours "$dom" "$prob" "$base.ours")"
  line=$(printf '%-32s %-30s %-16s' "$label" "$(basename "$prob")" "$ours_status $ours_time")
  tsv="$label"$'\t'"$ours_status"$'\t'"$ours_time"
  for m in $modes; do
    read -r st tm <<<"$(run_enhsp "$m" "$dom" "$prob" "$base.$m")"
    line+=$(printf ' %-16s' "$st $tm")
    tsv+=$'\t'"$st"$'\t'"$tm"
  done
  echo "$line"
  echo "$tsv" >>"$rows"
done < <(corpus_problems "$corpus" "$per_folder" "$only")

echo
awk -F'\t' -v modes="$modes" '
  function median(a, n,   i, j, t) {
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return n == 0 ? 0 : (n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2)
  }
  BEGIN { nm = split(modes, m, " ") }
  {
    total++
    if ($2 == "holds") ours++
    any = 0; best = 1e18
    for (k = 1; k <= nm; k++) {
      if ($(2 + 2 * k) == "holds") { peer[k]++; any = 1; if ($(3 + 2 * k) < best) best = $(3 + 2 * k) }
    }
    if (any) enhsp_any++
    if (any && $2 != "holds") missed = missed " " $1
    if (any && $2 == "holds") { n++; a[n] = $3; b[n] = best }
  }
  END {
    printf "problems %d; ours holds %d", total, ours
    for (k = 1; k <= nm; k++) printf "; enhsp %s holds %d", m[k], peer[k]
    printf "; enhsp (any preset) %d\n", enhsp_any
    printf "ENHSP solves and we do not:%s\n", missed == "" ? " none" : missed
    if (n > 0) {
      mo = median(a, n); me = median(b, n)
      printf "both hold on %d: median %.2f s (ours) vs %.2f s (ENHSP, best preset, JVM start included): ratio %.3f\n", n, mo, me, mo / me
    }
  }' "$rows"
echo "plans and logs: $out"
