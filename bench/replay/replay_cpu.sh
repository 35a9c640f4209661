#!/usr/bin/env bash
# The replay's CPU: flockxr-server --replay with 1 and 10 viewers at 1x and 4x, the server
# process's utime + stime from /proc over the measured window, in % of one core.
#
#   bench/replay/replay_cpu.sh [BUILD_DIR] [RECORD_S] [MEASURE_S] [RECORDING]
#
# Without RECORDING it first records one: flockxr-server --record DIR --run-for RECORD_S (the
# paper session, 3 simulated drones) with the scripted operator of deploy/scenarios/paper.yaml
# (flockxr-client --role operator --script). Then, each row on a fresh replay server: no viewer
# (the idle server); N headless clients (flockxr-client --role spectator, which plays at 1x);
# and N viewers of bench/replay/flockxr-replay-viewers at 1x and 4x (the headless client cannot
# set a speed; a viewer at the end of the recording plays it again from the start). Loopback only.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
record_s=${2:-60}
measure_s=${3:-20}
recording=${4:-}
server=$build/server/flockxr-server
client=$build/clients/headless/flockxr-client
viewers=$build/bench/replay/flockxr-replay-viewers
work=$(mktemp -d /tmp/flockxr-replay-cpu.XXXXXX)
pid=
cleanup() {
  [[ -n "$pid" ]] && kill "$pid" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT

# Starts flockxr-server with "$@" on a free loopback port: sets pid and port.
start_server() {
  "$server" --address 127.0.0.1 --port 0 "$@" >"$work/server.log" 2>&1 &
  pid=$!
  for _ in $(seq 100); do
    port=$(sed -n 's|.*open https\?://127\.0\.0\.1:\([0-9]*\)/.*|\1|p' "$work/server.log" | head -1)
    [[ -n "$port" ]] && return 0
    sleep 0.1
  done
  echo "replay_cpu: the server did not start:" >&2
  cat "$work/server.log" >&2
  exit 1
}
stop_server() {
  kill -INT "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  pid=
}
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
load() { cut -d' ' -f1 /proc/loadavg; }

if [[ -z "$recording" ]]; then
  start_server --record "$work/rec" --run-for "$record_s"
  "$client" --port "$port" --role operator --script "$root/deploy/scenarios/paper.yaml" --duration "$((record_s - 2))" \
    --quiet >"$work/operator.log" 2>&1 || true
  wait "$pid" || true
  pid=
  recording=$(ls "$work"/rec/*.mcap | head -1)
  echo "recorded: $(grep 'recorded' "$work/server.log" | tail -1)"
fi
session=$(basename "$recording" .mcap)
hz=$(getconf CLK_TCK)
echo "recording $recording ($(stat -c %s "$recording") bytes), measured ${measure_s} s per row"
echo "| viewers | speed | clients | server CPU | team states / viewer / s | frames / viewer / s | bytes / viewer / s | load |"
echo "|---|---|---|---|---|---|---|---|"

# The idle replay server.
start_server --replay "$recording"
sleep 2
c0=$(cpu_ticks "$pid")
sleep "$measure_s"
c1=$(cpu_ticks "$pid")
awk -v a="$c0" -v b="$c1" -v s="$measure_s" -v hz="$hz" -v l="$(load)" \
  'BEGIN { printf "| 0 | - | - | %.1f%% | - | - | - | %s |\n", 100 * (b - a) / hz / s, l }'
stop_server

for n in 1 10; do
  # Headless clients (1x): the server's CPU over measure_s while they watch.
  start_server --replay "$recording"
  for _ in $(seq "$n"); do
    "$client" --port "$port" --session "$session" --role spectator --duration "$((measure_s + 4))" --quiet \
      >>"$work/clients.log" 2>&1 &
  done
  sleep 2
  c0=$(cpu_ticks "$pid")
  sleep "$measure_s"
  c1=$(cpu_ticks "$pid")
  awk -v a="$c0" -v b="$c1" -v s="$measure_s" -v hz="$hz" -v n="$n" -v l="$(load)" \
    'BEGIN { printf "| %d | 1x | flockxr-client | %.1f%% | - | - | - | %s |\n", n, 100 * (b - a) / hz / s, l }'
  wait $(jobs -p | grep -v "^$pid\$") 2>/dev/null || true
  stop_server
  for speed in 1 4; do
    start_server --replay "$recording"
    row=$("$viewers" --port "$port" --session "$session" --viewers "$n" --speed "$speed" --duration "$measure_s" \
      --server-pid "$pid")
    # | viewers | speed | server CPU | team states | frames | bytes | joined, restarts |
    echo "$row" | awk -F'|' -v l="$(load)" '{ printf "|%s|%s| flockxr-replay-viewers (%s) |%s|%s|%s|%s| %s |\n", $2, $3, $8, $4, $5, $6, $7, l }' |
      sed 's/( */(/; s/ *)/)/'
    stop_server
  done
done
