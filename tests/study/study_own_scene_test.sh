#!/usr/bin/env bash
# flockxr-study --scenario FILE alone: the file's own world, start and goal (a scene of a user's
# own, derived from paper.yaml, without an operator script), 2 seeds, every condition flown by
# the operator model, and the family's report written for it: every condition's runs present
# and counted, the class own_scene, the paired differences over the seeds.
set -euo pipefail
exe="$1"; scenarios="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cat > "$out/my-room.yaml" <<YAML
base: $scenarios/paper.yaml
name: mine
goal: [4.0, 0.8, 1.0]
world:
  boxes: [{min: [1.8, -0.2, 0.0], max: [2.3, 1.2, 2.0]}]
  cylinders: [{center: [3.0, -1.4], radius_m: 0.3}]
operator: {steps: ~}
YAML
status=0
"$exe" --scenario "$out/my-room.yaml" --seeds 2 --jobs 2 --min-success 0.95 --out "$out/report" > "$out/log.txt" \
  2> "$out/progress.txt" || status=$?
cat "$out/log.txt"
fail() { echo "study: $1"; exit 1; }
[ "$status" -eq 0 ] || fail "the own scene failed the bar (exit $status)"
for f in table.md table.csv runs.csv success.svg scenes.svg paired_min_obstacle_distance_m.svg; do
  [ -s "$out/report/$f" ] || fail "missing $f"
done
grep -q "6/6 runs" "$out/progress.txt" || fail "the progress line did not count 6 runs"
# runs.csv: a header and 2 seeds x 3 conditions, all of scene 0, class own_scene.
[ "$(wc -l < "$out/report/runs.csv")" -eq 7 ] || fail "runs.csv should hold 6 runs"
for c in baseline shared autonomous; do
  [ "$(grep -c "^scene,0,own_scene,$c," "$out/report/runs.csv")" -eq 2 ] || fail "runs.csv lacks the 2 $c runs"
done
grep -q "^shared .*reached the goal in 2/2 runs" "$out/log.txt" || fail "shared control did not reach the goal twice"
grep -q "^# A scenario's own scene" "$out/report/table.md" || fail "table.md is not the own scene's"
grep -q "Scene: the scenario mine" "$out/report/table.md" || fail "table.md does not name the scenario"
grep -Eq "^\| reached the goal \| [0-2]/2 .* \| 2/2 .* \| [0-2]/2 .* \|$" "$out/report/table.md" ||
  fail "table.md does not count each condition's successes"
grep -q "^| own_scene | autonomous | " "$out/report/table.md" || fail "no per-class row of the autonomous team"
grep -q "^own_scene,min_obstacle_distance_m,2," "$out/report/table.csv" || fail "table.csv lacks the own scene's pairs"
grep -q "Seeds resampled" "$out/report/table.md" || fail "one scene: the bootstrap must resample seeds"
# A family's options without a family are refused with a reason.
if "$exe" --scenario "$out/my-room.yaml" --scene 1 --out "$out/x" 2> "$out/err.txt"; then exit 1; fi
grep -q "are for a family" "$out/err.txt"
echo "study: 1 passed, 0 failed"
