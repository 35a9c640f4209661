#!/usr/bin/env bash
# A mixed team on the loopback DDS domain $5: drone0 flies in flockxr-dronesim, drone1 and
# drone2 inside the server. The dronesim is killed (SIGKILL) while an operator drags the team:
# drone0 must be shown lost within 1 s while the other two stay in the team and keep moving;
# a restarted dronesim must bring drone0 back.
set -euo pipefail
server="$1"; dronesim="$2"; client="$3"; scenarios="$4"; domain="$5"
source "$(dirname "$0")/common.sh"
now() { date +%s.%N; }

scenario="$scenarios/paper.yaml"
start_server --scenario "$scenarios/mixed.yaml" --dds-domain "$domain" --run-for 90
grep -q "2 simulated drones and 1 over DDS" "$work/server.log"
start_dronesim --scenario "$scenarios/mixed.yaml" --domain "$domain"
wait_for "drone 'drone0' joined" 20 "$work/server.log"

"$client" --port "$port" --role operator --script "$scenario" --duration 24 --record-drones "$work/drones.csv" --quiet \
  > "$work/operator.log" &
client_pid=$!
pids+=("$client_pid")
sleep 8
killed=$(now)
kill -KILL "$sim_pid"
wait "$sim_pid" 2>/dev/null || true
wait_for "drone 'drone0' lost" 3 "$work/server.log"
sleep 4
restarted=$(now)
start_dronesim --scenario "$scenarios/mixed.yaml" --domain "$domain"
wait_for "drone 'drone0' rejoined" 20 "$work/server.log"
wait "$client_pid" || { cat "$work/operator.log"; exit 1; }

csv="$work/drones.csv"
lost_after=$(awk -F, -v k="$killed" '$4=="drone0" && $1>k && $8==1 {printf "%.3f", $1-k; exit}' "$csv")
[ -n "$lost_after" ] || { echo "drone0 was never shown lost"; exit 1; }
echo "drone0 shown lost ${lost_after} s after the kill"
awk -v t="$lost_after" 'BEGIN {exit !(t < 1.0)}' || { echo "drone0 lost after ${lost_after} s (> 1 s)"; exit 1; }
others_lost=$(awk -F, -v k="$killed" -v r="$restarted" '$1>k && $1<r && $4!="drone0" && $8==1' "$csv" | wc -l)
[ "$others_lost" -eq 0 ] || { echo "drone1 or drone2 were shown lost"; exit 1; }
moved=$(awk -F, -v k="$killed" -v r="$restarted" '$4=="drone1" && $1>k+1 && $1<r {
    if (!seen) {x0=$5; y0=$6; seen=1} x1=$5; y1=$6}
  END {printf "%.3f", sqrt((x1-x0)^2 + (y1-y0)^2)}' "$csv")
echo "drone1 moved ${moved} m while drone0 was lost"
awk -v m="$moved" 'BEGIN {exit !(m > 0.2)}' || { echo "the rest of the team did not go on"; exit 1; }
back=$(awk -F, -v r="$restarted" '$4=="drone0" && $1>r && $8==0' "$csv" | wc -l)
[ "$back" -gt 0 ] || { echo "drone0 did not rejoin in the browsers' view"; exit 1; }
stop_process "$sim_pid"
stop_process "$server_pid"
# The map was fused from both: drone0's clouds came over DDS (the others' in-process).
grep -qE "drone 'drone0': odometry [1-9][0-9]*, clouds [1-9]" "$work/server.log" || { cat "$work/server.log"; exit 1; }
echo "kill-rejoin: 1 passed, 0 failed"
