#!/usr/bin/env bash
# Our validator against VAL (../shared/peers/val) on the corpus reference
# plans, as written and mutated (shifted by 0.001 s; same-time steps spread
# 0.001 s apart). See bench/val_agreement.py's header for how both are run.
# Usage: bench/val_agreement.sh [BUILD_DIR] [-- options of val_agreement.py]
# Needs the peers; says so and exits 0 when they are absent (it is a measurement, not a test).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[[ $# -gt 0 ]] && shift
[[ ${1:-} == "--" ]] && shift
exe=$build/validator/validate
val=${VAL:-$root/../shared/peers/val/validate-val}
bench=$root/../shared/benchmarks
[[ -x $exe ]] || { echo "val_agreement: no $exe (build the 'validate' target)" >&2; exit 2; }
[[ -x $val ]] || { echo "val_agreement: skipped, no VAL at $val"; exit 0; }
[[ -d $bench ]] || { echo "val_agreement: skipped, no corpus at $bench"; exit 0; }
exec python3 "$root/bench/val_agreement.py" "$exe" "$val" "$bench" "$@"
