#!/usr/bin/env bash
# flockxr-server and flockxr-client as separate processes on 127.0.0.1 (a free port): the
# client joins as operator, plays the paper scenario's operator script and must bring the
# team to the goal; a spectator joins meanwhile and must not be able to move it.
set -euo pipefail
server="$1"; client="$2"; scenario="$3"
work="$(mktemp -d)"
cleanup() { if [ -n "${pid:-}" ]; then kill "$pid" 2>/dev/null || true; fi; wait 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT

"$server" --scenario "$scenario" --address 127.0.0.1 --port 0 --run-for 120 > "$work/server.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do
  port=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/server.log" | head -1 | cut -d: -f3 || true)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "the server did not start"; cat "$work/server.log"; exit 1; }

"$client" --port "$port" --role spectator --take-control --duration 3 --quiet > "$work/spectator.log" 2>&1 || true
grep -q "error Unauthorized: spectators cannot take control" "$work/spectator.log" || { cat "$work/spectator.log"; exit 1; }

"$client" --port "$port" --role operator --script "$scenario" --duration 90 --record "$work/team.csv" --quiet > "$work/operator.log"
grep -q "reached the goal" "$work/operator.log" || { cat "$work/operator.log"; exit 1; }
[ "$(head -1 "$work/team.csv" | cut -d, -f1)" = "t_s" ]
[ "$(wc -l < "$work/team.csv")" -gt 100 ]

kill -TERM "$pid"
for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then echo "the server did not stop on SIGTERM"; exit 1; fi
grep -q "shutting down" "$work/server.log"
echo "client-server: 1 passed, 0 failed"
