#!/usr/bin/env bash
# kill -9 of flockxr-server while the fleet flies over the loopback DDS domain $5 with an
# operator in control: every drone of flockxr-dronesim must hover on its failsafe within
# 0.5 s of its last command (the default --failsafe-timeout) and so within 0.6 s of the kill
# (the wall clock it prints when the failsafe engages, against the kill's);
# a server restarted on the same port must see every drone live again, and the operator
# (flockxr-client --reconnect) must rejoin on its own and take control again.
set -euo pipefail
server="$1"; dronesim="$2"; client="$3"; scenarios="$4"; domain="$5"
source "$(dirname "$0")/common.sh"
now() { date +%s.%N; }

start_server --scenario "$scenarios/fleet.yaml" --dds-domain "$domain"
first_port="$port"
# Line-buffered, so that each failsafe line lands in the log when it happens.
stdbuf -oL "$dronesim" --scenario "$scenarios/fleet.yaml" --domain "$domain" > "$work/dronesim.log" 2>&1 &
sim_pid=$!
pids+=("$sim_pid")
for id in drone0 drone1 drone2; do wait_for "drone '$id' joined" 20 "$work/server.log"; done

stdbuf -oL "$client" --port "$port" --role operator --script "$scenarios/paper.yaml" --duration 40 --reconnect --record-drones "$work/drones.csv" \
  --quiet > "$work/operator.log" 2>&1 &
client_pid=$!
pids+=("$client_pid")
sleep 6
grep -q "joined session" "$work/operator.log" || { cat "$work/operator.log"; exit 1; }

lines_before=$(wc -l < "$work/dronesim.log")
killed=$(now)
kill -KILL "$server_pid"
wait "$server_pid" 2>/dev/null || true
# Each failsafe line carries the dronesim's wall clock when it engaged.
for id in drone0 drone1 drone2; do wait_for "'$id' failsafe" 2 "$work/dronesim.log" > /dev/null; done
declare -A hovered
for id in drone0 drone1 drone2; do
  hovered[$id]=$(tail -n +"$((lines_before + 1))" "$work/dronesim.log" | grep "'$id' failsafe" | head -1 |
    sed -E 's/.*wall clock ([0-9.]+) s.*/\1/' | awk -v k="$killed" '{printf "%.3f", $1 - k}')
done
for id in drone0 drone1 drone2; do
  at="${hovered[$id]:-}"
  [ -n "$at" ] || { echo "$id never hovered on its failsafe"; cat "$work/dronesim.log"; exit 1; }
  echo "$id hovers on its failsafe ${at} s after the kill"
  awk -v t="$at" 'BEGIN {exit !(t <= 0.6)}' || { echo "$id's failsafe came ${at} s after the kill (> 0.6 s)"; exit 1; }
done

restarted=$(now)
"$server" --address 127.0.0.1 --port "$first_port" --scenario "$scenarios/fleet.yaml" --dds-domain "$domain" \
  > "$work/server2.log" 2>&1 &
server_pid=$!
pids+=("$server_pid")
for id in drone0 drone1 drone2; do wait_for "drone '$id' joined" 20 "$work/server2.log"; done
wait_for "reconnected" 10 "$work/operator.log"
# Live again in what the operator receives: TeamStates after the restart with no drone lost.
for _ in $(seq 1 50); do
  live=$(awk -F, -v r="$restarted" '$1 > r + 1 && $8 == 0' "$work/drones.csv" | cut -d, -f4 | sort -u | wc -l)
  [ "$live" -eq 3 ] && break
  sleep 0.2
done
[ "$live" -eq 3 ] || { echo "only $live drones live after the restart"; exit 1; }
echo "after the restart: the operator rejoined, 3 drones live"
stop_process "$client_pid" || true
stop_process "$server_pid"
echo "server-kill: 1 passed, 0 failed"
