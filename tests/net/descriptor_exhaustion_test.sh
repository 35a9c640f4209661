#!/usr/bin/env bash
# Defect 2 of issue 11: after the descriptors ran out once, the server never accepted again.
# flockxr-server runs under `prlimit --nofile=128`; 150 WebSocket upgrades that never send a
# hello exhaust its descriptors (accept fails with EMFILE, logged); once they are closed, a new
# client must be accepted and served: /healthz answers and flockxr-client joins. Also: the
# --log-level flag (warn here: the accept errors show, info lines do not).
set -euo pipefail
server="$1"; client="$2"; scenario="$3"
source "$(dirname "$0")/../support/processes.sh"
cat > "$work/server.yaml" <<YAML
limits: {hello_timeout_s: 120, max_connections: 1000, max_connections_per_address: 1000}
sessions: [{name: paper, scenario: $scenario}]
YAML
real_server="$server"
server="$work/limited-server"
printf '#!/bin/sh\nexec prlimit --nofile=128:128 "%s" "$@"\n' "$real_server" > "$server"
chmod +x "$server"
if "$real_server" --log-level verbose --run-for 1 > /dev/null 2>&1; then echo "--log-level verbose was accepted"; exit 1; fi
start_server --config "$work/server.yaml" --run-for 120 --log-level warn  # accept errors are warnings

request=$'GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n'
fds=()
for _ in $(seq 1 150); do
  exec {fd}<>"/dev/tcp/127.0.0.1/$port"
  printf '%s' "$request" >&"$fd"
  fds+=("$fd")
done
open_fds() { ls "/proc/$server_pid/fd" | wc -l; }
for _ in $(seq 1 100); do [ "$(open_fds)" -ge 127 ] && break; sleep 0.1; done
[ "$(open_fds)" -ge 127 ] || { echo "the server's descriptors did not run out: $(open_fds) open"; cat "$work/server.log"; exit 1; }
sleep 0.5  # a few accepts fail meanwhile
for fd in "${fds[@]}"; do exec {fd}>&-; done

# Served again: health, and a WebSocket client that joins.
healthz() {  # the body of GET /healthz, within 2 s
  local h
  exec {h}<>"/dev/tcp/127.0.0.1/$port" || return 1
  printf 'GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n' >&"$h"
  timeout 2 cat <&"$h" | tail -1 | tr -d '\r'
  exec {h}>&-
}
healthy=""
for _ in $(seq 1 10); do
  healthy=$(healthz || true)
  [ "$healthy" = "ok" ] && break
  sleep 0.1
done
[ "$healthy" = "ok" ] || { echo "/healthz does not answer after the descriptors came back"; tail -20 "$work/server.log"; exit 1; }
"$client" --port "$port" --role spectator --duration 2 > "$work/client.log" 2>&1 || { cat "$work/client.log"; exit 1; }
grep -q "joined" "$work/client.log" || { echo "flockxr-client did not join"; cat "$work/client.log"; exit 1; }
grep -q "accept: Too many open files; accepting again in 100 ms" "$work/server.log" || {
  echo "the accept error was not logged"; cat "$work/server.log"; exit 1; }
if grep -q ": info: " "$work/server.log"; then echo "--log-level warn wrote info lines"; cat "$work/server.log"; exit 1; fi
echo "descriptor exhaustion: accepts again after EMFILE ($(grep -c 'accept: Too many open files' "$work/server.log") accept errors logged)"
