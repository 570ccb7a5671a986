# Sourced by the bench scripts that run both executables: sets root, build
# (BUILD, else build-bench, else build), planner and validate, and exits 2
# when either is missing.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-bench}
[ -x "$build/planner/planner" ] || build=$root/build
planner=$build/planner/planner
validate=$build/validator/validate
for x in "$planner" "$validate"; do
  [ -x "$x" ] || { echo "missing $x (build targets planner validate rover_power)" >&2; exit 2; }
done
