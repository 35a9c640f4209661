#!/usr/bin/env bash
# flockxr-server's recordings on 127.0.0.1 (a free port), end to end:
#  1. a scripted operator's session recorded (--record) and closed by SIGINT: the reference MCAP
#     reader (npm @mcap/core) opens it and decodes every channel (recording_reference_test.mjs);
#  2. a server killed with SIGKILL while recording: the torn file reads with McapStreamReader,
#     --recover makes it a complete indexed file again, within about a second of the kill;
#  3. --replay serves the recording: a spectator gets team states, a take_control is refused;
#  4. a write failure (the file size limit of `ulimit -f`): the recording stops with a log line
#     and a notice to the admins, the session goes on.
set -euo pipefail
server="$1"; client="$2"; scenario="$3"; schema="$4"; flatc="$5"; node="$6"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../support/processes.sh"
reference() { "$node" "$here/recording_reference_test.mjs" --schema "$schema" --flatc "$flatc" "$@"; }
stop_server() {  # SIGINT, then wait for it to finish its recording
  kill -INT "$1"
  for _ in $(seq 1 100); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  echo "the server did not stop on SIGINT"; cat "$work/server.log"; exit 1
}

echo "== 1. a recorded session"
start_server --scenario "$scenario" --record "$work/rec" --run-for 120
"$client" --port "$port" --role operator --script "$scenario" --duration 12 --quiet > "$work/operator.log"
stop_server "$server_pid"
grep "recording session 'paper' to" "$work/server.log"
grep -E "recorded [0-9]+ messages \(0 dropped" "$work/server.log" || { cat "$work/server.log"; exit 1; }
file=$(ls "$work"/rec/paper_*.mcap)
reference --file "$file" --expect-commands

echo "== 2. kill -9 while recording, then --recover"
start_server --scenario "$scenario" --record "$work/rec9" --run-for 120
"$client" --port "$port" --role operator --script "$scenario" --duration 20 --quiet > "$work/operator9.log" &
client9=$!
pids+=("$client9")
sleep 7
kill_ns=$(date +%s%N)
kill -KILL "$server_pid"
wait "$client9" 2>/dev/null || true
torn=$(ls "$work"/rec9/paper_*.mcap)
if "$server" --replay "$torn" --port 0 --run-for 1 > "$work/torn.log" 2>&1; then echo "a torn file was served"; exit 1; fi
grep "flockxr-server --recover" "$work/torn.log" || { cat "$work/torn.log"; exit 1; }
"$server" --recover "$torn" | tee "$work/recover.log"
recovered="${torn%.mcap}.recovered.mcap"
reference --file "$recovered" --torn "$torn" | tee "$work/reference9.log"
last_ns=$(grep -o 'torn_last_log_time_ns=[0-9]*' "$work/reference9.log" | cut -d= -f2)
lost_ms=$(( (kill_ns - last_ns) / 1000000 ))
echo "the recovered file ends ${lost_ms} ms before the kill"
[ "$lost_ms" -lt 1600 ] || { echo "more than about a second was lost"; exit 1; }

echo "== 3. --replay"
start_server --replay "$file" --run-for 60
name=$(basename "$file" .mcap)
"$client" --port "$port" --session "$name" --role operator --take-control --duration 4 > "$work/viewer.log" 2>&1 || true
grep -E "summary: .* [1-9][0-9]* team states" "$work/viewer.log" || { cat "$work/viewer.log"; exit 1; }
grep -q "is a replay; every viewer is a spectator" "$work/viewer.log" || { cat "$work/viewer.log"; exit 1; }
stop_server "$server_pid"

echo "== 4. a write failure stops the recording, not the session"
(
  ulimit -f 64  # 64 KiB: the recording's writes fail beyond it (EFBIG)
  exec "$server" --address 127.0.0.1 --port 0 --scenario "$scenario" --record "$work/recfull" --run-for 60
) > "$work/server.log" 2>&1 &
server_pid=$!
pids+=("$server_pid")
for _ in $(seq 1 100); do port=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/server.log" | head -1 | cut -d: -f3 || true); [ -n "$port" ] && break; sleep 0.1; done
"$client" --port "$port" --role admin --duration 15 > "$work/admin_full.log" 2>&1 &
admin=$!
pids+=("$admin")
"$client" --port "$port" --role operator --script "$scenario" --duration 15 --quiet > "$work/operator_full.log"
wait "$admin" || true
grep -E "error Internal: recording .* stopped" "$work/admin_full.log" || { echo "the admin was not told"; cat "$work/admin_full.log"; exit 1; }
grep -E "recording .* stopped: .*File too large" "$work/server.log" || { echo "the recording did not stop"; cat "$work/server.log"; exit 1; }
# The team went on at its rate (50 Hz: 750 states in 15 s) while the recording had stopped.
states=$(grep -o '[0-9]* team states' "$work/operator_full.log" | cut -d' ' -f1)
[ "${states:-0}" -ge 500 ] || { echo "the session did not go on: $states team states in 15 s"; cat "$work/operator_full.log"; exit 1; }
stop_server "$server_pid"
echo "record-replay: 4 passed, 0 failed"
