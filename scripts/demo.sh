#!/usr/bin/env bash
# Installs what FlockXR needs, builds it into build/ and runs the main job
# (scripts/demo-session.sh): flockxr-server with the paper's scenario (three simulated drones) on
# 127.0.0.1:8080, or the scenario given, and a headless operator (flockxr-client) that joins its
# session, takes control and flies that scenario's own operator to its goal (its operator
# script, or the operator model when it has none). The server keeps running afterwards, with
# the web client at its URL, until Ctrl-C.
# Extra arguments go to flockxr-server (e.g. --scenario my-room.yaml, --config deploy/server.yaml,
# --port 9000).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" --target flockxr-server flockxr-client flockxr-webxr
exec "$root/scripts/demo-session.sh" "$@"
