#!/usr/bin/env bash
# The method on a small family: 8 scenes (two of each class), one seed, both conditions.
# Asserts what the method must meet: each condition reaches the goal in at least 95 % of the
# runs, no drone comes closer than 0.15 m to an obstacle, and in shared control none comes closer
# than the planner's clearance minus the team's spread (flockxr-study exits 3 otherwise), and
# that the report is written.
set -euo pipefail
exe="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
"$exe" --family 8 --seeds 1 --jobs 2 --min-success 0.95 --out "$out" > "$out/log.txt" 2> "$out/progress.txt" || status=$?
cat "$out/log.txt"
[ "$status" -eq 0 ] || { echo "study: the family failed the bar (exit $status)"; exit 1; }
grep -q "^shared .* 0 with a collision, 0 inside the clearance margin$" "$out/log.txt"
for f in table.md table.csv runs.csv scenes.svg paired_min_obstacle_distance_m.svg; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
[ "$(wc -l < "$out/runs.csv")" -eq 17 ] || { echo "runs.csv should hold 16 runs"; exit 1; }
grep -q "^all,min_obstacle_distance_m,8," "$out/table.csv"
grep -q "16/16 runs" "$out/progress.txt"
# Bad input is refused with a reason and a non-zero exit.
if "$exe" --out "$out" 2> "$out/err.txt"; then exit 1; fi
grep -q "nothing to do" "$out/err.txt"
echo "study: 1 passed, 0 failed"
