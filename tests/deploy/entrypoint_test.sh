#!/usr/bin/env bash
# The containers' entry point outside a container: `entrypoint.sh server` with the container
# configuration (TLS, self-signed) on a free port, `entrypoint.sh dronesim` with the fleet
# scenario, both through the containers' Cyclone XML (here on the loopback interface and
# domain $4); the fleet's drones join, `entrypoint.sh healthcheck` passes on /healthz, a
# missing configuration is refused.
set -euo pipefail
server="$1"; dronesim="$2"; deploy="$3"; domain="$4"
source "$(dirname "$0")/../support/processes.sh"

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
unset CYCLONEDDS_URI
export FLOCKXR_SERVER_BIN="$server" FLOCKXR_DRONESIM_BIN="$dronesim" FLOCKXR_PORT="$port" FLOCKXR_ADDRESS=127.0.0.1 \
  FLOCKXR_DDS_DOMAIN="$domain" FLOCKXR_DDS_INTERFACE=lo FLOCKXR_DDS_PEERS=127.0.0.1

if FLOCKXR_CONFIG=/nonexistent.yaml "$deploy/entrypoint.sh" server 2> "$work/err.txt"; then exit 1; fi
grep -q "FLOCKXR_CONFIG: /nonexistent.yaml does not exist" "$work/err.txt"
if "$deploy/entrypoint.sh" healthcheck; then echo "healthcheck passed without a server"; exit 1; fi

"$deploy/entrypoint.sh" server --run-for 60 > "$work/server.log" 2>&1 &
pids+=($!)
"$deploy/entrypoint.sh" dronesim --run-for 60 > "$work/dronesim.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do grep -q "open https://127.0.0.1:$port/" "$work/server.log" && break; sleep 0.1; done
grep -q "open https://127.0.0.1:$port/" "$work/server.log" || { cat "$work/server.log"; exit 1; }
"$deploy/entrypoint.sh" healthcheck || { echo "healthcheck failed"; cat "$work/server.log"; exit 1; }
for id in drone0 drone1 drone2; do
  for _ in $(seq 1 200); do grep -q "drone '$id' joined" "$work/server.log" && break; sleep 0.1; done
  grep -q "drone '$id' joined" "$work/server.log" || { echo "$id did not join"; cat "$work/server.log" "$work/dronesim.log"; exit 1; }
done
echo "entrypoint: 1 passed, 0 failed"
