#!/usr/bin/env bash
# The demo's run, once built (scripts/demo.sh installs and builds, then runs this): starts
# flockxr-server with the arguments given (e.g. --scenario my-room.yaml, --config
# deploy/server.yaml, --port 9000), reads from its banner the URL and the first session with
# its scenario file, and has a headless operator (flockxr-client) join that session, take
# control and fly that scenario's own operator to its goal: its operator script, or the
# operator model when it has none. The server keeps running afterwards, with the web client at
# its URL, until Ctrl-C (or its --run-for).
# FLOCKXR_SERVER and FLOCKXR_CLIENT name other binaries than the build's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
server="${FLOCKXR_SERVER:-$root/build/server/flockxr-server}"
client="${FLOCKXR_CLIENT:-$root/build/clients/headless/flockxr-client}"
log="$(mktemp)"
"$server" "$@" > >(tee "$log") 2>&1 &
pid=$!
trap 'kill -TERM "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -f "$log"' EXIT
url=""
for _ in $(seq 1 100); do
  url=$(grep -o 'open https\?://[^ ]*:[0-9]*/' "$log" | head -1 | cut -d' ' -f2 || true)
  [ -n "$url" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
[ -n "$url" ] || { echo "flockxr-server did not start"; exit 1; }
port="${url##*:}"; port="${port%/}"
# The banner's "session 'NAME' with ... (SCENARIO FILE)" lines: the first session is the one flown.
line=$(grep -m1 "^flockxr-server: session '.*' with .* (.*)$" "$log" || true)
[ -n "$line" ] || { echo "flockxr-server named no session with its scenario"; exit 1; }
session="${line#flockxr-server: session \'}"; session="${session%%\' with *}"
scenario="${line##* (}"; scenario="${scenario%)}"
tls=(); [ "${url%%:*}" = https ] && tls=(--tls)
echo
echo "A headless operator joins session '$session', takes control and flies the operator of $scenario to its goal:"
"$client" --port "$port" "${tls[@]}" --role operator --session "$session" --script "$scenario" --duration 120 || true
echo
echo "The server keeps running: open ${url/0.0.0.0/127.0.0.1} in a browser, press Take control and"
echo "drag the red marker (WebSocket /ws). Ctrl-C stops it."
wait "$pid"
