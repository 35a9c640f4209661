#!/usr/bin/env bash
# The paper's experiment through the real stack: for each condition, RUNS runs of
# flockxr-server (a fresh one per run, 127.0.0.1, a free port) with flockxr-client playing the
# scenario's operator script and measuring Table II from the TeamStates it receives. The
# client joins after the team settled (4 s) plus a delay stratified over one replan period
# ((k - 0.5) / RUNS of it for run k), as the offline experiment draws its takeover moment, so
# both meet the replan schedule at every phase. Writes OUT/server_runs.csv and prints each
# metric's server mean beside the offline mean ± sd of docs/experiment/runs.csv.
# Usage: clients/experiment/through_server.sh [runs=10] [out=/tmp/flockxr-through-server] [build dir=build]
# Real time: about 35 s per run.
set -euo pipefail
runs="${1:-10}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${2:-/tmp/flockxr-through-server}"; build="${3:-$root/build}"
server="$build/server/flockxr-server"; client="$build/clients/headless/flockxr-client"
paper="$root/deploy/scenarios/paper.yaml"; offline="$root/docs/experiment/runs.csv"
source "$root/tests/support/processes.sh"
mkdir -p "$out"
period=$(awk '/^ *replan_period_s:/ {print $2; exit}' "$paper")
printf 'base: %s\nplanner: {rho_usr: 0.0}\n' "$paper" > "$work/baseline.yaml"

metrics="distance_traveled_m time_to_goal_s mean_velocity_mps min_obstacle_distance_m min_inter_agent_distance_m mean_user_force_n reached_goal"
echo "condition,run,join_delay_s,${metrics// /,}" > "$out/server_runs.csv"
for condition in baseline shared; do
  scenario="$paper"; [ "$condition" = baseline ] && scenario="$work/baseline.yaml"
  for k in $(seq 1 "$runs"); do
    delay=$(awk -v k="$k" -v n="$runs" -v p="$period" 'BEGIN { printf "%.3f", 4 + (k - 0.5) / n * p }')
    start_server --scenario "$scenario" --run-for 150
    sleep "$delay"
    "$client" --port "$port" --role operator --script "$scenario" --duration 90 --metrics "$work/m.csv" --quiet \
      > "$work/client.log" 2>&1 || { cat "$work/client.log"; exit 1; }
    kill -TERM "$server_pid"; wait "$server_pid" 2>/dev/null || true
    row="$condition,$k,$delay"
    for m in $metrics; do row="$row,$(grep "^$m," "$work/m.csv" | cut -d, -f2)"; done
    echo "$row" >> "$out/server_runs.csv"
    echo "$condition run $k/$runs (joined after $delay s): $(grep '^metrics:' "$work/client.log")" >&2
  done
done

# Per condition and metric: server mean (its sd) against offline mean ± sd, and the gap in
# offline standard deviations.
awk -F, -v metrics="$metrics" '
  function stats(sum, sq, n) { m = sum / n; return n > 1 ? sqrt((sq - n * m * m) / (n - 1)) : 0 }
  FNR == 1 { for (i = 1; i <= NF; ++i) col[FILENAME, $i] = i; next }
  { c = $1; for (j = 1; j <= nm; ++j) { v = $(col[FILENAME, name[j]]); s[FILENAME, c, j] += v; q[FILENAME, c, j] += v * v } n[FILENAME, c]++ }
  BEGIN { nm = split(metrics, name, " ") }
  END {
    printf "| metric | baseline: server | baseline: offline | shared: server | shared: offline |\n|---|---|---|---|---|\n"
    for (j = 1; j <= nm; ++j) {
      printf "| %s |", name[j]
      for (k = 1; k <= 2; ++k) {
        c = k == 1 ? "baseline" : "shared"
        ns = n[SRV, c]; no = n[OFF, c]
        ms = s[SRV, c, j] / ns; ss = stats(s[SRV, c, j], q[SRV, c, j], ns)
        mo = s[OFF, c, j] / no; so = stats(s[OFF, c, j], q[OFF, c, j], no)
        printf " %.2f (sd %.2f, %+.1f offline sd) | %.2f ± %.2f |", ms, ss, (so > 0 ? (ms - mo) / so : 0), mo, so
      }
      printf "\n"
    }
  }' SRV="$out/server_runs.csv" OFF="$offline" "$out/server_runs.csv" "$offline"
