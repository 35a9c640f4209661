#!/usr/bin/env bash
# flockxr-dds-bench: N drones in flockxr-dronesim at 50 Hz odometry and 10 Hz clouds over DDS
# on loopback, against flockxr-server (all drones `link: dds`) and one headless spectator.
# Prints a markdown row: latency from a drone's sample to the browser (the TeamState's newest
# drone stamp to its arrival at the client: DDS hop, team tick, encoding, WebSocket), the DDS
# hop alone (server side), command -> drone (server write to dronesim take), and the CPU of
# the server and of the dronesim over the measured window.
# Usage: bench/dds/dds_bench.sh <drones> [seconds=20] [build dir=build] [sensor WxH=64x48]
set -euo pipefail
n="${1:?number of drones}"; seconds="${2:-20}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${3:-$root/build}"; sensor="${4:-64x48}"
width="${sensor%x*}"; height="${sensor#*x}"
server="$build/server/flockxr-server"; dronesim="$build/clients/dronesim/flockxr-dronesim"
client="$build/clients/headless/flockxr-client"
domain="${FLOCKXR_BENCH_DOMAIN:-60}"
export CYCLONEDDS_URI="file://$root/tests/dds/cyclonedds-loopback.xml"
source "$root/tests/support/processes.sh"

# N drones on a 1.5 m grid in an open room with two columns ahead; the team holds.
{
  echo "name: dds_bench"
  echo "goal: [20.0, 0.0, 1.0]"
  echo "drones:"
  side=$(awk -v n="$n" 'BEGIN {s = int(sqrt(n)); if (s * s < n) s++; print s}')
  for i in $(seq 0 $((n - 1))); do
    awk -v i="$i" -v s="$side" 'BEGIN {printf "  - {id: d%d, position: [%.2f, %.2f, 1.0], link: dds}\n", i, -1.5 * int(i / s), 1.5 * (i % s)}'
  done
  echo "world: {floor: true, boxes: [{min: [4, -2, 0], max: [5, -1, 2.5]}, {min: [4, 3, 0], max: [5, 4, 2.5]}]}"
  echo "loop: {control_rate_hz: 50}"
  echo "sensor: {width_px: $width, height_px: $height, rate_hz: 10}"
} > "$work/scenario.yaml"

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz=$(getconf CLK_TCK)

start_server --scenario "$work/scenario.yaml" --dds-domain "$domain" --run-for $((seconds + 60))
"$dronesim" --scenario "$work/scenario.yaml" --domain "$domain" --quiet > "$work/dronesim.log" 2>&1 &
sim_pid=$!; pids+=("$sim_pid")
for _ in $(seq 1 300); do [ "$(grep -c "joined" "$work/server.log")" -ge "$n" ] && break; sleep 0.1; done
[ "$(grep -c "joined" "$work/server.log")" -ge "$n" ] || { echo "not every drone joined"; tail "$work/server.log"; exit 1; }

warmup=3
"$client" --port "$port" --session dds_bench --role spectator --duration $((seconds + warmup)) --record-drones "$work/drones.csv" --quiet \
  > "$work/client.log" 2>&1 &
client_pid=$!; pids+=("$client_pid")
sleep "$warmup"
s0=$(cpu_ticks "$server_pid"); d0=$(cpu_ticks "$sim_pid"); t0=$(date +%s.%N)
sleep "$seconds"
s1=$(cpu_ticks "$server_pid"); d1=$(cpu_ticks "$sim_pid"); t1=$(date +%s.%N)
wait "$client_pid"
kill -TERM "$sim_pid"; wait "$sim_pid" || true
kill -TERM "$server_pid"; wait "$server_pid" || true

# One latency per TeamState (its rows share time_s), inside the measured window.
awk -F, -v a="$t0" -v b="$t1" 'NR > 1 && $1 >= a && $1 <= b && $2 != last {print $3; last = $2}' "$work/drones.csv" \
  | sort -g > "$work/age.txt"
pct() { awk -v q="$1" '{v[NR] = $1} END {if (NR == 0) {print "nan"; exit} i = int(q * (NR - 1) + 0.5) + 1; printf "%.1f", v[i]}' "$work/age.txt"; }
states=$(wc -l < "$work/age.txt")
lost=$(awk -F, -v a="$t0" -v b="$t1" 'NR > 1 && $1 >= a && $1 <= b && $8 == 1' "$work/drones.csv" | wc -l)
cmd=$(grep "command latency" "$work/dronesim.log" | sed 's/.*p50 \([0-9.]*\) ms, p99 \([0-9.]*\) ms.*/\1 | \2/')
hop=$(grep "odometry age" "$work/server.log" | sed 's/.*p50 \([0-9.]*\) ms, p99 \([0-9.]*\) ms.*/\1 | \2/')
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
cpu() { awk -v x="$1" -v y="$2" -v hz="$hz" -v w="$wall" 'BEGIN {printf "%.0f", 100 * (y - x) / hz / w}'; }
printf "| %d | %s x %s | %s | %s | %s | %s | %s | %s%% | %s%% | %d |\n" "$n" "$width" "$height" "$states" \
  "$(pct 0.5)" "$(pct 0.99)" "$hop" "$cmd" "$(cpu "$s0" "$s1")" "$(cpu "$d0" "$d1")" "$lost"
