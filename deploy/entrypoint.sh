#!/usr/bin/env bash
# The containers' entry point (also runs outside a container): `entrypoint.sh server`,
# `entrypoint.sh dronesim` or `entrypoint.sh healthcheck`; extra arguments go to the program.
# Configuration: a mounted file plus the environment (docs/DEPLOY.md lists every variable).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
role="${1:-server}"
[ $# -gt 0 ] && shift
bin="${FLOCKXR_BIN_DIR:-/usr/local/bin}"
server_bin="${FLOCKXR_SERVER_BIN:-$bin/flockxr-server}"
dronesim_bin="${FLOCKXR_DRONESIM_BIN:-$bin/flockxr-dronesim}"

fail() { echo "entrypoint: $*" >&2; exit 2; }

# Cyclone DDS: the containers' unicast configuration unless CYCLONEDDS_URI says otherwise.
if [ -z "${CYCLONEDDS_URI:-}" ] && [ -f "$here/cyclonedds.container.xml" ]; then
  export CYCLONEDDS_URI="file://$here/cyclonedds.container.xml"
fi
domain_args() { if [ -n "${FLOCKXR_DDS_DOMAIN:-}" ]; then echo "$1 $FLOCKXR_DDS_DOMAIN"; fi; }

case "$role" in
  server)
    config="${FLOCKXR_CONFIG:-$here/server.container.yaml}"
    [ -f "$config" ] || fail "FLOCKXR_CONFIG: $config does not exist (mount the server's configuration there)"
    args=(--config "$config" --address "${FLOCKXR_ADDRESS:-0.0.0.0}")
    [ -n "${FLOCKXR_PORT:-}" ] && args+=(--port "$FLOCKXR_PORT")
    [ "${FLOCKXR_TLS_SELF_SIGNED:-0}" = "1" ] && args+=(--tls-self-signed)
    # shellcheck disable=SC2207
    args+=($(domain_args --dds-domain))
    exec "$server_bin" "${args[@]}" "$@"
    ;;
  dronesim)
    scenario="${FLOCKXR_SCENARIO:-$here/scenarios/fleet.yaml}"
    [ -f "$scenario" ] || fail "FLOCKXR_SCENARIO: $scenario does not exist"
    args=(--scenario "$scenario" --failsafe-timeout "${FLOCKXR_FAILSAFE_TIMEOUT_S:-0.5}")
    [ -n "${FLOCKXR_DRONES:-}" ] && args+=(--drones "$FLOCKXR_DRONES")
    # shellcheck disable=SC2207
    args+=($(domain_args --domain))
    exec "$dronesim_bin" "${args[@]}" "$@"
    ;;
  healthcheck)
    url="${FLOCKXR_HEALTH_URL:-https://127.0.0.1:${FLOCKXR_PORT:-8443}/healthz}"
    # -k: the server's certificate may be self-signed; this checks liveness, not identity.
    [ "$(curl -fsSk --max-time 3 "$url")" = "ok" ]
    ;;
  *)
    fail "unknown role '$role' (server, dronesim or healthcheck)"
    ;;
esac
