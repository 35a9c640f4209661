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

# Cyclone DDS, unless CYCLONEDDS_URI says otherwise: the interface FLOCKXR_DDS_INTERFACE
# (default: Cyclone picks one) and, when FLOCKXR_DDS_PEERS lists addresses (comma-separated),
# unicast discovery to them with multicast off; without peers, multicast discovery.
cyclone_config() {
  local general="" discovery="<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"
  if [ -n "${FLOCKXR_DDS_INTERFACE:-}" ]; then
    general="<Interfaces><NetworkInterface name=\"$FLOCKXR_DDS_INTERFACE\"/></Interfaces>"
  fi
  if [ -n "${FLOCKXR_DDS_PEERS:-}" ]; then
    local peer peers=""
    IFS=',' read -r -a peer_list <<< "$FLOCKXR_DDS_PEERS"
    for peer in "${peer_list[@]}"; do
      peer="${peer// /}"
      [ -n "$peer" ] && peers+="<Peer Address=\"$peer\"/>"
    done
    general+="<AllowMulticast>false</AllowMulticast>"
    discovery+="<Peers>$peers</Peers>"
  fi
  echo "<CycloneDDS><Domain Id=\"any\"><General>$general</General><Discovery>$discovery</Discovery></Domain></CycloneDDS>"
}
dds_setup() {
  if [ -z "${CYCLONEDDS_URI:-}" ]; then
    CYCLONEDDS_URI="$(cyclone_config)"
    export CYCLONEDDS_URI
    echo "entrypoint: DDS interface ${FLOCKXR_DDS_INTERFACE:-(automatic)}, peers ${FLOCKXR_DDS_PEERS:-(multicast discovery)}, domain ${FLOCKXR_DDS_DOMAIN:-(from the configuration)}" >&2
  fi
}
domain_args() { if [ -n "${FLOCKXR_DDS_DOMAIN:-}" ]; then echo "$1 $FLOCKXR_DDS_DOMAIN"; fi; }

case "$role" in
  server)
    config="${FLOCKXR_CONFIG:-$here/server.container.yaml}"
    [ -f "$config" ] || fail "FLOCKXR_CONFIG: $config does not exist (mount the server's configuration there)"
    args=(--config "$config" --address "${FLOCKXR_ADDRESS:-0.0.0.0}")
    [ -n "${FLOCKXR_PORT:-}" ] && args+=(--port "$FLOCKXR_PORT")
    [ -n "${FLOCKXR_WEB_ROOT:-}" ] && args+=(--web-root "$FLOCKXR_WEB_ROOT")
    [ "${FLOCKXR_TLS_SELF_SIGNED:-0}" = "1" ] && args+=(--tls-self-signed)
    # shellcheck disable=SC2207
    args+=($(domain_args --dds-domain))
    dds_setup
    exec "$server_bin" "${args[@]}" "$@"
    ;;
  dronesim)
    scenario="${FLOCKXR_SCENARIO:-$here/scenarios/fleet.yaml}"
    [ -f "$scenario" ] || fail "FLOCKXR_SCENARIO: $scenario does not exist"
    args=(--scenario "$scenario" --failsafe-timeout "${FLOCKXR_FAILSAFE_TIMEOUT_S:-0.5}")
    [ -n "${FLOCKXR_DRONES:-}" ] && args+=(--drones "$FLOCKXR_DRONES")
    # shellcheck disable=SC2207
    args+=($(domain_args --domain))
    dds_setup
    exec "$dronesim_bin" "${args[@]}" "$@"
    ;;
  healthcheck)
    # By what the container runs (its process 1): the fleet serves no HTTP, so it is healthy
    # while flockxr-dronesim runs (the container stops when it exits); anything else is the
    # server, healthy when /healthz answers ok.
    main="$(tr '\0' '\n' < /proc/1/cmdline 2>/dev/null | head -1 || true)"
    if [ "$(basename "${main:-none}")" = "flockxr-dronesim" ]; then
      [ "$(awk '/^State:/ {print $2}' /proc/1/status)" != "Z" ]
    else
      url="${FLOCKXR_HEALTH_URL:-https://127.0.0.1:${FLOCKXR_PORT:-8443}/healthz}"
      # -k: the server's certificate may be self-signed; this checks liveness, not identity.
      [ "$(curl -fsSk --max-time 3 "$url")" = "ok" ]
    fi
    ;;
  *)
    fail "unknown role '$role' (server, dronesim or healthcheck)"
    ;;
esac
