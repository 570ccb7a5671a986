#!/usr/bin/env bash
# Builds the libFuzzer targets in build-fuzz (clang, ASan+UBSan, every
# library instrumented) and runs one of them for SECONDS (default 600):
#
#   fuzz/run.sh [parser|plan_reader|replay] [SECONDS]
#
# Seeds are copied at run time into a git-ignored folder fuzz/corpus-TARGET/
# (benchmark files are never committed; the fuzzer adds the inputs it finds
# there, so later runs start where earlier ones ended):
#   parser       every .pddl file under 64 KB of the project and ../shared/benchmarks
#   plan_reader  every plan of the project, of fuzz/seeds-replay and of the benchmarks
#   replay       the plans of fuzz/seeds-replay (written for the target's own
#                task), each behind a mode byte (ordering, integrator, trace)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-parser}
seconds=${2:-600}
case $target in parser | plan_reader | replay) ;; *) echo "unknown target '$target'" >&2; exit 2 ;; esac
build=$root/build-fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPDDLPLUS_FUZZ=ON \
  -DPDDLPLUS_TESTS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" >/dev/null
cmake --build "$build" -j2 --target "fuzz_$target"
corpus=$root/fuzz/corpus-$target
mkdir -p "$corpus"
seed() { cp "$1" "$corpus/$(echo "$1$2" | md5sum | cut -c1-16)$2"; }
plans() {
  find "$root/problems" "$root/tests" "$root/fuzz/seeds-replay" "$root/../shared/benchmarks" \
    -type f \( -name '*.plan' -o -iname '*plan*.txt' \) -size -64k 2>/dev/null
}
case $target in
parser)
  find "$root/domains" "$root/problems" "$root/tests" "$root/../shared/benchmarks" \
    -name '*.pddl' -size -64k 2>/dev/null | while read -r f; do seed "$f" .pddl; done
  extra=(-dict="$root/fuzz/pddl.dict" -max_len=65536) ;;
plan_reader)
  plans | while read -r f; do seed "$f" .plan; done
  extra=(-max_len=16384) ;;
replay)
  for f in "$root"/fuzz/seeds-replay/*.plan; do
    for mode in 0 1 2 4 6 8 16 32; do
      printf "\\x$(printf %02x $mode)" | cat - "$f" >"$corpus/$(basename "$f" .plan)-$mode"
    done
  done
  extra=(-max_len=4096) ;;
esac
cd "$root/fuzz"
exec "$build/fuzz/fuzz_$target" "$corpus" "${extra[@]}" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
