#!/usr/bin/env bash
# Fan-out of one flockxr-server to spectators in other processes (issue 18's first figure).
# Usage: bench/load/fanout.sh BUILD_DIR DRONES "CLIENTS..." PROCESSES [SECONDS]
#   e.g. bench/load/fanout.sh build 10 "100 300 1000" 8 20
# Starts flockxr-server on 127.0.0.1 with the paper session and DRONES simulated drones (a
# lattice of d_ref spacing, derived from paper.yaml), then for each client count runs
# flockxr-load-clients against it and prints its row. The header names the columns.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "$1" && pwd)"; drones="$2"; counts="$3"; processes="$4"; seconds="${5:-15}"
server="$build/server/flockxr-server"
source "$root/tests/support/processes.sh"
{
  echo "base: $root/deploy/scenarios/paper.yaml"
  echo "drones:"
  for ((i = 0; i < drones; i++)); do
    echo "  - {id: drone$i, position: [$(awk -v i=$i 'BEGIN{printf "%.2f, %.2f", -1.5*int(i/4), 1.5*(i%4)-2.25}'), 1.0], yaw_deg: 0}"
  done
} > "$work/scenario.yaml"
ulimit -n 65536 2>/dev/null || ulimit -n "$(ulimit -Hn)"
start_server --scenario "$work/scenario.yaml" --log-level warn
echo "# $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $drones drones, $processes client processes, ${seconds} s per row"
echo "| drones | clients | processes | state p50 ms | state p99 ms | command p50 ms | command p99 ms (samples of sent) | server CPU | bytes/client/s median | min / max | closed | load generator CPU |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for c in $counts; do
  "$build/bench/load/flockxr-load-clients" --port "$port" --clients "$c" --processes "$processes" \
    --duration "$seconds" --warmup 4 --server-pid "$server_pid" --label "$drones"
done
