#!/usr/bin/env bash
# HDA* over MPI ranks (planner-mpi) against serial A* on the rover family
# (problems/rover-*.pddl, each with domains/rover-domain.pddl): for each
# problem, serial A* (planner --optimal) and planner-mpi --optimal under
# `mpirun -np N` for each N of RANKS, each run RUNS times; a table of the
# median search time, the states expanded (summed over the ranks), the
# speed-up (serial time over MPI time), the search overhead (expanded on N
# ranks over expanded serially) and whether the optimal costs agree (they
# must).
#
#   bench/hda_mpi.sh [TIME_LIMIT=300]
#
# Environment:
#   BUILD=DIR     build directory (default: build-bench, else build)
#   RANKS="1 2"   the rank counts to run (default "1 2")
#   RUNS=N        runs of each configuration (default 3); time is their median
#   ONLY=REGEX    only the problems whose file name matches REGEX (default: rover-problem and rover-3m)
#   MPIRUN=...    the launcher and its options (default: mpirun as root, oversubscribed, shared memory
#                 without single-copy, which containers refuse)
#   OUT=DIR       where the JSON statistics and logs go (default a temp dir)
#
# search_s is rank 0's wall time from entering the search to the plan read
# back (--json search_seconds); mpirun's start-up is not in it.
set -u
# shellcheck source=bench/tools.sh
source "$(dirname "$0")/tools.sh"
limit=${1:-300}
ranks_list=${RANKS:-1 2}
runs=${RUNS:-3}
only=${ONLY:-^rover-(problem|3m)$}
out=${OUT:-$(mktemp -d /tmp/hda_mpi.XXXXXX)}
mpirun=${MPIRUN:-mpirun --allow-run-as-root --oversubscribe --mca btl_vader_single_copy_mechanism none}
planner_mpi=$build/planner/planner-mpi
[ -x "$planner_mpi" ] || { echo "missing $planner_mpi (build target planner-mpi; needs MPI)" >&2; exit 2; }
mkdir -p "$out"
domain=$root/domains/rover-domain.pddl

stat() { jq -r "(.rounds | last | $2) // \"-\"" "$1" 2>/dev/null || echo -; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

# run TAG PROBLEM RANKS (0 = the serial planner): RUNS runs, JSON in $out/TAG.i.json
run() {
  for i in $(seq 1 "$runs"); do
    if [ "$3" = 0 ]; then
      timeout $((limit + 60)) "$planner" "$domain" "$2" --optimal --no-validate --quiet \
        --time-limit "$limit" --json "$out/$1.$i.json" >/dev/null 2>"$out/$1.$i.err"
    else
      # shellcheck disable=SC2086
      timeout $((limit + 60)) $mpirun -np "$3" "$planner_mpi" "$domain" "$2" --optimal --no-validate --quiet \
        --time-limit "$limit" --json "$out/$1.$i.json" >/dev/null 2>"$out/$1.$i.err"
    fi
  done
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-14s %6s %12s %10s %10s %9s %9s %-5s\n' problem ranks cost expanded search_s speed-up overhead same
for p in "$root"/problems/rover-*.pddl; do
  name=$(basename "$p" .pddl)
  [[ $name =~ $only ]] || continue
  run "$name.serial" "$p" 0
  s1=$(for i in $(seq 1 "$runs"); do stat "$out/$name.serial.$i.json" .search_seconds; done | median)
  c1=$(stat "$out/$name.serial.1.json" .cost)
  e1=$(stat "$out/$name.serial.1.json" .expanded)
  printf '%-14s %6s %12.3f %10s %10.3f %9s %9s %-5s\n' "$name" serial "$c1" "$e1" "$s1" 1.00 1.000 -
  for n in $ranks_list; do
    run "$name.np$n" "$p" "$n"
    sn=$(for i in $(seq 1 "$runs"); do stat "$out/$name.np$n.$i.json" .search_seconds; done | median)
    en=$(for i in $(seq 1 "$runs"); do stat "$out/$name.np$n.$i.json" .expanded; done | median)
    cn=$(stat "$out/$name.np$n.1.json" .cost)
    same=yes
    for i in $(seq 1 "$runs"); do
      awk -v a="$c1" -v b="$(stat "$out/$name.np$n.$i.json" .cost)" \
        'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a == b || d <= 1e-9 * a) }' || same=NO
    done
    speed=$(awk -v a="$s1" -v b="$sn" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }')
    over=$(awk -v a="$e1" -v b="$en" 'BEGIN { if (a > 0) printf "%.3f", b / a; else print "-" }')
    printf '%-14s %6s %12.3f %10s %10.3f %9s %9s %-5s\n' "$name" "$n" "$cn" "$en" "$sn" "$speed" "$over" "$same"
  done
done
echo "  search_s: median of $runs runs (--json search_seconds; rank 0's for planner-mpi); expanded: median, summed over ranks"
echo "  speed-up = serial search_s / search_s; overhead = expanded / serial expanded; same = every run found the serial cost"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "Machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(free -g | awk '/^Mem:/ { print $2 }') GB"
echo "JSON statistics and logs: $out"
