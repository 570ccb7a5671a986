#!/usr/bin/env bash
# The main job: install what is missing, build, plan the rover case study
# (domains/rover-domain.pddl, problems/rover-problem.pddl) with its timeline
# and summary (--report), then check the written plan with the validator.
# Extra arguments go to the planner. Exit status: the planner's, or the
# validator's when the planner succeeded and the validator did not.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
domain=$root/domains/rover-domain.pddl
problem=$root/problems/rover-problem.pddl
plan=$root/build/rover-problem.plan
"$root/build/planner/planner" "$domain" "$problem" --report --plan-out "$plan" "$@"
echo
echo "validate $domain $problem $plan"
"$root/build/validator/validate" "$domain" "$problem" "$plan"
