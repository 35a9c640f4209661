#!/usr/bin/env bash
# The method on a small family: 8 scenes (one of each class, the four that defeat a local
# planner among them), one seed, three conditions (baseline, shared, autonomous).
# Asserts what the method must meet: shared control reaches the goal in at least 95 % of the
# runs of every class, no drone of any condition comes closer than 0.15 m to an obstacle nor two
# drones closer than the scenario's floor (0.4 m centre to centre), and in shared control none
# comes closer than the planner's clearance minus the team's spread (flockxr-study exits 3
# otherwise), and that the report is written. The baseline's and the autonomous team's rates are
# printed, not required (docs/EXPERIMENT.md has them).
set -euo pipefail
exe="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
"$exe" --family 8 --seeds 1 --jobs 2 --min-success 0.95 --out "$out" > "$out/log.txt" 2> "$out/progress.txt" || status=$?
cat "$out/log.txt"
[ "$status" -eq 0 ] || { echo "study: the family failed the bar (exit $status)"; exit 1; }
grep -q "^shared .* 0 with a collision, 0 inside the clearance margin, 0 with a drone-to-drone near collision$" "$out/log.txt"
grep -q "^baseline .* 0 with a collision, .* 0 with a drone-to-drone near collision$" "$out/log.txt"
grep -q "^autonomous .* 0 with a collision, .* 0 with a drone-to-drone near collision$" "$out/log.txt"
for f in table.md table.csv runs.csv scenes.svg paired_min_obstacle_distance_m.svg; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
[ -s "$out/success.svg" ] || { echo "missing success.svg"; exit 1; }
[ "$(wc -l < "$out/runs.csv")" -eq 25 ] || { echo "runs.csv should hold 24 runs"; exit 1; }
grep -q "^all,min_obstacle_distance_m,8," "$out/table.csv"
grep -q "24/24 runs" "$out/progress.txt"
# Shared control reaches the goal on every scene of every class (the bar above is per class),
# and the report gives each class and condition its Wilson interval.
grep -q "^shared     reached the goal in 8/8 runs" "$out/log.txt"
for class in two_columns column_row doorway clutter pocket wide_wall dead_end s_bend; do
  grep -q "^| $class | shared | 1/1 \[21, 100\] % |" "$out/table.md" || { echo "no shared row for $class"; exit 1; }
  grep -q "^| $class | autonomous | " "$out/table.md" || { echo "no autonomous row for $class"; exit 1; }
done
# Bad input is refused with a reason and a non-zero exit.
if "$exe" --out "$out" 2> "$out/err.txt"; then exit 1; fi
grep -q "nothing to do" "$out/err.txt"
echo "study: 1 passed, 0 failed"
