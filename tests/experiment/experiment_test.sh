#!/usr/bin/env bash
# Runs flockxr-experiment on the paper's scenario (one seed) and checks what it writes:
# the table's header and rows, both conditions reaching the goal, the three plots, and that
# the same run twice gives the same metrics.
set -euo pipefail
exe="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$exe" --out "$out" --seeds 1 --trace > "$out/log.txt"
grep -q "seed 1/1 baseline" "$out/log.txt"
grep -q "seed 1/1 shared" "$out/log.txt"
[ "$(head -1 "$out/table.csv")" = "metric,baseline,shared" ]
for row in distance_traveled_m time_to_goal_s mean_velocity_mps min_obstacle_distance_m \
           min_inter_agent_distance_m mean_user_force_n reached_goal; do
  grep -q "^$row," "$out/table.csv" || { echo "missing row $row"; exit 1; }
done
grep -q "^reached_goal,1.0000,1.0000$" "$out/table.csv" || { echo "a condition did not reach the goal"; cat "$out/table.csv"; exit 1; }
for f in trajectories.svg obstacle_distance.svg inter_agent_distance.svg table.md runs.csv; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q "<svg" "$out/trajectories.svg"
# The route figures and the per-sample traces.
head -1 "$out/runs.csv" | grep -q ",bar_lateral_m,plan_lateral_m,max_pull_offset_m,min_clearance_margin_m,takeover_delay_s$"
# The operator takes control at a seeded moment within one replan period (2 s in paper.yaml),
# the same in both conditions.
delays="$(tail -n +2 "$out/runs.csv" | awk -F, '{print $NF}' | sort -u)"
[ "$(echo "$delays" | wc -l)" = 1 ] || { echo "the conditions took control at different moments: $delays"; exit 1; }
awk -v d="$delays" 'BEGIN { exit !(d >= 0 && d < 2) }' || { echo "takeover delay $delays outside [0, 2) s"; exit 1; }
for c in baseline shared; do
  [ "$(head -1 "$out/trace_${c}_1.csv" | cut -d, -f1-3)" = "t_s,bar_x,bar_y" ] || { echo "bad trace_${c}_1.csv"; exit 1; }
done
# Offline runs are bounded by the planner's expansions, not the clock: a second run repeats the
# first bit for bit, however loaded the machine.
mkdir "$out/again"
"$exe" --out "$out/again" --seeds 1 > "$out/again/log.txt"
cmp "$out/runs.csv" "$out/again/runs.csv" || { echo "two identical runs gave different metrics"; exit 1; }
# Bad input is refused with a reason and a non-zero exit.
if "$exe" --out "$out" --scenario /nonexistent.yaml 2> "$out/err.txt"; then exit 1; fi
grep -q "cannot be opened" "$out/err.txt"
echo "experiment: 1 passed, 0 failed"
