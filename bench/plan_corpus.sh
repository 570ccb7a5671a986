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
# Each problem is first run with the default search (A*, optimal). Only when
# A* hits the time limit is it run again with --satisficing (greedy best-first);
# the "mode" column says which run the row reports. `timeout` guards each run
# at TIME_LIMIT + 30 s in case the planner does not stop itself.
# Pairing of problems with domains follows each folder's SOURCE.md; for the
# Patty folders we use the plain domain.pddl + instances/ (not the delta/
# re-encodings with an explicit clock: the planner discretises time itself).
# Problem files that SOURCE.md flags as truncated are skipped.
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

# label  folder  domain  problem-glob (relative to the folder)
entries=(
  "solar-rover--dino solar-rover--dino solarrover.pddl prob*.pddl"
  "nonlinear-solar-rover--dino nonlinear-solar-rover--dino solarrover.pddl prob*.pddl"
  "powered-descent-1d--dino powered-descent-1d--dino descent.pddl prob_*.pddl"
  "car--dino car--dino car.pddl prob*.pddl"
  "planetary-lander--upmurphi planetary-lander--upmurphi planetary_lander.pddl planetary_lander_problem.pddl"
  "car-nodrag--smtplan car-nodrag--smtplan car_domain_nodrag.pddl car_prob*.pddl"
  "generator-events--smtplan generator-events--smtplan gen_events_domain.pddl gen_events_prob*.pddl"
  "car-linear-mt-sc--enhsp car-linear-mt-sc--enhsp domain.pddl instances/*.pddl"
  "convoys-mt--enhsp convoys-mt--enhsp domain.pddl instances/*.pddl"
  "generator-durative--enhsp(lin) generator-durative--enhsp domain.pddl lin_instances/*.pddl"
  "generator-durative--enhsp(nl) generator-durative--enhsp domain_nl.pddl non_lin_instances/*.pddl"
  "intercept-mt-sc--enhsp intercept-mt-sc--enhsp domain.pddl instances/*.pddl"
  "coffee--val coffee--val coffeemaking.pddl coffeeproblem.pddl"
  "drive--val drive--val drivedomain.pddl drive-problem.pddl"
  "sleeping-beauty-capacitor--val sleeping-beauty-capacitor--val sleepingbeauty.pddl sleepingbeauty-problem*.pddl"
  "sleeping-beauty-alarm--val sleeping-beauty-alarm--val sleepingbeauty.pddl sleepingbeauty-problem.pddl"
  "vending-machine--val vending-machine--val vendingmachine.pddl vendingmachine-problem.pddl"
  "baxter baxter domain.pddl instances/*.pddl"
  "baxter-multi baxter-multi domain.pddl instances/*.pddl"
  "descent--patty descent--patty domain.pddl instances/*.pddl"
  "hvac hvac domain.pddl instances/*.pddl"
  "linear-car--patty linear-car--patty domain.pddl instances/*.pddl"
  "linear-car-2--patty linear-car-2--patty domain.pddl instances/*.pddl"
  "linear-car-simple--patty linear-car-simple--patty domain.pddl instances/*.pddl"
  "linear-generator--patty linear-generator--patty domain.pddl instances/*.pddl"
  "ot-car--patty ot-car--patty domain.pddl instances/*.pddl"
  "solar-rover--patty solar-rover--patty domain.pddl instances/*.pddl"
  "utc--patty utc--patty domain.pddl instances/*.pddl"
  "utc2--patty utc2--patty domain.pddl instances/*.pddl"
  "car--nyx car--nyx car.pddl pb*.pddl"
  "convoys-mt--nyx convoys-mt--nyx domain.pddl pb*.pddl"
  "lg-process--nyx lg-process--nyx generator.pddl pb*.pddl"
  "sleeping-beauty--nyx sleeping-beauty--nyx sleepingbeauty.pddl pb*.pddl"
  "vending-machine--nyx vending-machine--nyx vendingmachine.pddl pb*.pddl"
  "minecraft--nyx minecraft--nyx minecraft_domain.pddl pb*.pddl"
  "car-nl--up car-nl--up d.pddl p.pddl"
  "car-linear--up car-linear--up domain.pddl sample.pddl"
  "car-nonlinear--enhsp car-nonlinear--enhsp domain.pddl instances/*.pddl"
  "medication(linearised) medication linearised/domain.pddl problem.pddl"
  "medication(nonlinear) medication nonlinear/domain.pddl problem.pddl"
  "moped moped domain.pddl problem.pddl"
  "smartphone smartphone domain.pddl problem.pddl"
  "robotics-d2v3--pddlplus robotics-d2v3--pddlplus domain_d2v3_pddlplus.pddl problem_plus_*.pddl"
  "linear-generator--dino linear-generator--dino generator.pddl prob*.pddl"
  "nonlinear-generator--dino nonlinear-generator--dino generator.pddl prob*.pddl"
  "tank-typed--upmurphi tank-typed--upmurphi tank_domain.pddl tank_problem.pddl"
  "generator-linear--upmurphi generator-linear--upmurphi genlinear.pddl genproblinear.pddl"
  "generator-linear--smtplan generator-linear--smtplan gen_linear_domain.pddl gen_linear_prob*.pddl"
  "generator-nonlinear--smtplan generator-nonlinear--smtplan gen_nonlinear_domain.pddl gen_nonlinear_prob*.pddl"
  "generator-toricelli--smtplan generator-toricelli--smtplan gen_toricelli_domain.pddl gen_toricelli_prob*.pddl"
  "tanks-toricelli--val tanks-toricelli--val tank-domain.pddl tank-problem.pddl"
)

status_name() {
  case $1 in
    0) echo solved ;; 3) echo bad-input ;; 4) echo unsolvable ;; 5) echo time ;;
    6) echo memory ;; 7) echo invalid ;; 124) echo time ;; *) echo "exit-$1" ;;
  esac
}

# jq over the last search round of a --json file; "-" when absent.
json_stat() { jq -r "(.rounds | last | $2) // \"-\"" "$1" 2>/dev/null || echo -; }

attempted=0 solved=0 valid=0
rows=()
run_one() {  # run_one LABEL DOMAIN PROBLEM MODE -> sets rc, row
  local label=$1 dom=$2 prob=$3 mode=$4 base flags=() t0 t1 secs exp cost val vrc
  base=$out/${label//[()]/_}__$(basename "$prob" .pddl)__$mode
  [ "$mode" = gbfs ] && flags=(--satisficing)
  rm -f "$base.plan" "$base.json"
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # PLANNER_FLAGS is a list of words
  timeout $((limit + 30)) "$planner" "$dom" "$prob" ${PLANNER_FLAGS:-} --time-limit "$limit" --memory-limit 4000 \
    "${flags[@]}" --json "$base.json" --plan-out "$base.plan" >"$base.out" 2>"$base.err"
  rc=$?
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  exp=$(json_stat "$base.json" .expanded)
  cost=$(json_stat "$base.json" .cost)
  val=-
  if [ -s "$base.plan" ] && { [ $rc -eq 0 ] || [ $rc -eq 7 ]; }; then
    "$validate" "$dom" "$prob" "$base.plan" >"$base.val" 2>&1
    vrc=$?
    case $vrc in 0) val=valid ;; 7) val=INVALID ;; 3) val=bad-input ;; *) val="exit-$vrc" ;; esac
  fi
  row=$(printf '%-32s %-34s %-5s %-10s %8s %10s %12s %-9s' "$label" "$(basename "$prob")" \
    "$mode" "$(status_name $rc)" "$secs" "$exp" "$cost" "$val")
  last_val=$val
}

printf '%-32s %-34s %-5s %-10s %8s %10s %12s %-9s\n' folder problem mode status time_s expanded cost validity
for e in "${entries[@]}"; do
  read -r label folder dom glob <<<"$e"
  [[ $label =~ $only ]] || continue
  dir=$corpus/$folder
  [ -f "$dir/$dom" ] || { printf '%-32s (domain %s missing)\n' "$label" "$dom"; continue; }
  # The folder's problems (files declaring a problem, not plans), smallest first.
  mapfile -t probs < <(for p in $dir/$glob; do
      [ -f "$p" ] || continue
      [[ $(basename "$p") == *_plan.pddl ]] && continue
      grep -qi '(problem' "$p" || continue
      # Files SOURCE.md flags as truncated (unbalanced parentheses) are not tried.
      grep -qF -- "- ${p#"$dir"/}: unbalanced" "$dir/SOURCE.md" 2>/dev/null && continue
      printf '%s\t%s\n' "$(stat -c %s "$p" 2>/dev/null || wc -c <"$p")" "$p"
    done | sort -n -k1,1 -k2,2 | head -n "$per_folder" | cut -f2)
  for p in "${probs[@]}"; do
    attempted=$((attempted + 1))
    run_one "$label" "$dir/$dom" "$p" astar
    if [ $rc -eq 5 ] || [ $rc -eq 124 ]; then
      echo "$row"
      run_one "$label" "$dir/$dom" "$p" gbfs
    fi
    echo "$row"
    [ $rc -eq 0 ] && solved=$((solved + 1))
    [ "$last_val" = valid ] && valid=$((valid + 1))
  done
done
echo
echo "solved $solved / attempted $attempted (time limit ${limit} s per run); plans valid by our validator: $valid"
echo "plans, JSON statistics and planner logs: $out"
