#!/usr/bin/env bash
# Runs every case of tests/bad/cases/ (one ctest test, `bad_inputs`):
#
#   run.sh PLANNER VALIDATE SOURCE_DIR WORK_DIR [CASE_REGEX]
#
# A case is a folder cases/NAME/ holding its input files and
#   cmd       one line: `planner ARGS...` or `validate ARGS...`; $D is the
#             case folder, $W a fresh work folder for outputs (word-split,
#             no other shell expansion than these two variables)
#   exit      the expected exit code (core/load/exit_codes.h)
#   stderr    optional: lines that must each appear, in this order, in the
#             tool's stderr (fixed strings, not patterns; $D and $W expanded)
#   stdout    optional: the same for stdout
#   absent    optional: lines that must NOT appear in stderr or stdout
#   setup     optional: a bash script run first, in $W, with D and W set
#             (to make big or special inputs that are not worth committing)
#   post      optional: a bash script run after the tool, with D, W and RC
#             set; a non-zero exit fails the case (to check files on disk)
# Each run is limited to 120 s of wall time; running over is a failure (a
# hang is a bug, whatever the input).
set -u
planner=$(realpath "$1") validate=$(realpath "$2") src=$(realpath "$3") work=$4 only=${5:-.}
cases=$src/tests/bad/cases
failed=0 passed=0
contains_in_order() {  # contains_in_order EXPECTED_FILE ACTUAL_FILE
  local pos=0 line rest found
  # Only the first 200 KB: bash's pattern removal is slow on a huge output
  # (a tool that echoes a 10 MB token must fail its case, not stall it).
  rest=$(head -c 200000 "$2")
  while IFS= read -r line || [ -n "$line" ]; do
    [ -z "$line" ] && continue
    line=${line//\$D/$D}
    line=${line//\$W/$W}
    found=${rest#*"$line"}
    if [ "$found" = "$rest" ]; then echo "missing: $line"; return 1; fi
    rest=$found
  done <"$1"
  return 0
}
for dir in "$cases"/*/; do
  name=$(basename "$dir")
  [[ $name =~ $only ]] || continue
  D=${dir%/}
  W=$work/$name
  rm -rf "$W" && mkdir -p "$W"
  why=""
  if [ -f "$D/setup" ]; then (cd "$W" && D=$D W=$W bash "$D/setup") || why="setup failed"; fi
  read -r tool args <"$D/cmd"
  args=${args//\$D/$D}
  args=${args//\$W/$W}
  case $tool in planner) exe=$planner ;; validate) exe=$validate ;; *) exe="" why="unknown tool '$tool'" ;; esac
  rc=-1
  if [ -z "$why" ]; then
    # shellcheck disable=SC2086  # the case's arguments are a word list
    (cd "$W" && timeout 120 "$exe" $args >"$W/.stdout" 2>"$W/.stderr" </dev/null)
    rc=$?
    expected=$(tr -d ' \n' <"$D/exit")
    [ $rc -eq 124 ] && why="timed out (120 s)"
    [ -z "$why" ] && [ "$rc" != "$expected" ] && why="exit $rc, expected $expected"
    if [ -z "$why" ] && [ -f "$D/stderr" ]; then why=$(contains_in_order "$D/stderr" "$W/.stderr") || why="stderr $why"; fi
    if [ -z "$why" ] && [ -f "$D/stdout" ]; then why=$(contains_in_order "$D/stdout" "$W/.stdout") || why="stdout $why"; fi
    if [ -z "$why" ] && [ -f "$D/absent" ]; then
      while IFS= read -r line; do
        [ -z "$line" ] && continue
        if grep -qF -- "$line" "$W/.stderr" "$W/.stdout"; then why="unexpected: $line"; break; fi
      done <"$D/absent"
    fi
    if [ -z "$why" ] && [ -f "$D/post" ]; then
      (cd "$W" && D=$D W=$W RC=$rc bash "$D/post") >"$W/.post" 2>&1 || why="post check: $(tail -1 "$W/.post")"
    fi
  fi
  if [ -n "$why" ]; then
    failed=$((failed + 1))
    echo "FAIL $name: $why"
    echo "  --- stderr:"; head -c 2000 "$W/.stderr" 2>/dev/null | sed 's/^/  /'
  else
    passed=$((passed + 1))
    echo "ok   $name"
  fi
done
echo "bad inputs: $passed passed, $failed failed"
[ $failed -eq 0 ] && [ $passed -gt 0 ]
