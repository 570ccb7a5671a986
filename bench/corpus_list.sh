# Sourced by the corpus bench scripts: the PDDL+ problems of the shared
# corpus they run, paired with their domains as each folder's SOURCE.md
# says. For the Patty folders the plain domain.pddl + instances/ are used,
# not the delta/ re-encodings (those add a clock of their own; the planner
# discretises time itself). Problem files SOURCE.md flags as truncated are
# skipped.
#
#   corpus_problems CORPUS PER_FOLDER ONLY
# prints "label<TAB>domain<TAB>problem" for the PER_FOLDER smallest
# problems (by bytes) of each folder whose label matches the regex ONLY.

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

corpus_problems() {
  local corpus=$1 per_folder=$2 only=$3 e label folder dom glob dir p
  for e in "${entries[@]}"; do
    read -r label folder dom glob <<<"$e"
    [[ $label =~ $only ]] || continue
    dir=$corpus/$folder
    [ -f "$dir/$dom" ] || { echo "(domain $dom of $label missing)" >&2; continue; }
    for p in $dir/$glob; do
      [ -f "$p" ] || continue
      [[ $(basename "$p") == *_plan.pddl ]] && continue
      grep -qi '(problem' "$p" || continue
      grep -qF -- "- ${p#"$dir"/}: unbalanced" "$dir/SOURCE.md" 2>/dev/null && continue
      printf '%s\t%s\n' "$(stat -c %s "$p" 2>/dev/null || wc -c <"$p")" "$p"
    done | sort -n -k1,1 -k2,2 | head -n "$per_folder" | cut -f2 | while read -r p; do
      printf '%s\t%s\t%s\n' "$label" "$dir/$dom" "$p"
    done
  done
}
