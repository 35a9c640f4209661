#!/usr/bin/env bash
# Installs what FlockXR needs, builds it into build/ and runs the main job: flockxr-server with
# the paper's scenario (three simulated drones) on 127.0.0.1:8080, and a headless operator
# (flockxr-client) that takes control and drags the team to the goal with the scenario's
# operator script. The server keeps running afterwards, with the web client at its URL, until Ctrl-C.
# Extra arguments go to flockxr-server (e.g. --config deploy/server.yaml, --port 9000).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" --target flockxr-server flockxr-client flockxr-webxr
server="$root/build/server/flockxr-server"
client="$root/build/clients/headless/flockxr-client"
log="$(mktemp)"
"$server" "$@" > >(tee "$log") 2>&1 &
pid=$!
trap 'kill -TERM "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -f "$log"' EXIT
port=""
for _ in $(seq 1 100); do
  port=$(grep -o 'http://[0-9.]*:[0-9]*' "$log" | head -1 | sed 's/.*://' || true)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "flockxr-server did not start"; exit 1; }
echo
echo "A headless operator takes control and drags the team to the goal:"
"$client" --port "$port" --role operator --script "$root/deploy/scenarios/paper.yaml" --duration 120 || true
echo
echo "The server keeps running: open http://127.0.0.1:$port/ in a browser, press Take control and"
echo "drag the red marker (WebSocket /ws). Ctrl-C stops it."
wait "$pid"
