#!/usr/bin/env bash
# flockxr-server and flockxr-dronesim as separate processes on the loopback DDS domain $5:
# all three drones of the paper's scenario fly in the dronesim; a headless operator plays the
# scenario's script and the team must reach the goal.
set -euo pipefail
server="$1"; dronesim="$2"; client="$3"; scenarios="$4"; domain="$5"
source "$(dirname "$0")/common.sh"

scenario="$scenarios/paper.yaml"
start_server --scenario "$scenarios/fleet.yaml" --dds-domain "$domain" --run-for 150
grep -q "0 simulated drones and 3 over DDS" "$work/server.log"
start_dronesim --scenario "$scenarios/fleet.yaml" --domain "$domain"
for id in drone0 drone1 drone2; do wait_for "drone '$id' joined" 20 "$work/server.log"; done

"$client" --port "$port" --role operator --script "$scenario" --duration 100 --record "$work/team.csv" --quiet > "$work/operator.log"
grep -q "reached the goal" "$work/operator.log" || { cat "$work/operator.log"; tail -20 "$work/server.log"; exit 1; }

stop_process "$sim_pid"
stop_process "$server_pid"
cat "$work/server.log" | grep "^dds:" || true
grep -q "drone 'drone0': odometry [1-9][0-9]*, clouds [1-9]" "$work/server.log"
# A cloud that arrives before the drone's first odometry has no pose (no_pose); nothing else is refused.
if grep -E "^dds: drone .*refused [1-9]" "$work/server.log" | grep -vqE "refused ([0-9]+) \(no_pose \1\)$"; then
  echo "valid samples were refused"; exit 1
fi
grep -q "command latency" "$work/dronesim.1.log"
echo "fleet-goal: 1 passed, 0 failed"
