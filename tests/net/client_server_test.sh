#!/usr/bin/env bash
# flockxr-server and flockxr-client as separate processes on 127.0.0.1 (a free port): the
# client joins as operator, plays the paper scenario's operator script and must bring the
# team to the goal; a spectator joins meanwhile and must not be able to move it. The run's
# Table II metrics, measured from what the client saw, must agree with the offline experiment's
# shared-control column (docs/experiment/table.csv) within generous bands: the same scenario
# through the real server, sockets and actors.
set -euo pipefail
server="$1"; client="$2"; scenario="$3"; offline="${4:-}"
source "$(dirname "$0")/../support/processes.sh"
start_server --scenario "$scenario" --run-for 120
pid=$server_pid

"$client" --port "$port" --role spectator --take-control --duration 3 --quiet > "$work/spectator.log" 2>&1 || true
grep -q "error Unauthorized: spectators cannot take control" "$work/spectator.log" || { cat "$work/spectator.log"; exit 1; }

"$client" --port "$port" --role operator --script "$scenario" --duration 90 --record "$work/team.csv" --metrics "$work/metrics.csv" \
  --quiet > "$work/operator.log"
grep -q "reached the goal" "$work/operator.log" || { cat "$work/operator.log"; exit 1; }
[ "$(head -1 "$work/team.csv" | cut -d, -f1)" = "t_s" ]
[ "$(wc -l < "$work/team.csv")" -gt 100 ]
cat "$work/operator.log" | grep "^metrics:"
metric() { grep "^$1," "$2" | cut -d, -f"$3"; }
[ "$(metric reached_goal "$work/metrics.csv" 2)" = "1" ] || { cat "$work/metrics.csv"; exit 1; }
if [ -n "$offline" ]; then
  # within: value, offline value, absolute band
  within() { awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { exit !((a - b) <= d && (b - a) <= d) }'; }
  for row in "min_obstacle_distance_m 0.2" "min_inter_agent_distance_m 0.25" "time_to_goal_s 12" "distance_traveled_m 3"; do
    set -- $row
    live=$(metric "$1" "$work/metrics.csv" 2); ref=$(metric "$1" "$offline" 3)
    within "$live" "$ref" "$2" || { echo "$1: $live through the server, $ref offline (band $2)"; cat "$work/metrics.csv"; exit 1; }
  done
fi

kill -TERM "$pid"
for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then echo "the server did not stop on SIGTERM"; exit 1; fi
grep -q "shutting down" "$work/server.log"
echo "client-server: 1 passed, 0 failed"
