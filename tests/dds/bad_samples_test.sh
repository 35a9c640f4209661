#!/usr/bin/env bash
# Malformed samples on the loopback DDS domain $5 are refused and counted, never crash the
# server: flockxr_dds_bad_samples writes them for drone0 (link: dds) while a spectator
# watches (deploy/scenarios/mixed.yaml: drone0 over DDS); the server keeps answering /healthz
# and sending team states, and its summary at
# exit counts every kind of refusal.
set -euo pipefail
server="$1"; injector="$2"; client="$3"; scenarios="$4"; domain="$5"
source "$(dirname "$0")/common.sh"

cat > "$work/server.yaml" <<YAML
dds:
  domain_id: $domain
  max_cloud_points: 1000
sessions:
  - name: paper
    scenario: $scenarios/mixed.yaml
YAML
start_server --config "$work/server.yaml" --run-for 60
"$client" --port "$port" --role spectator --duration 6 --record-drones "$work/drones.csv" --quiet > "$work/spectator.log" &
client_pid=$!
pids+=("$client_pid")
"$injector" "$domain" drone0 2000 > "$work/injector.log" 2>&1 || { cat "$work/injector.log"; exit 1; }
[ "$(curl -fsS "http://127.0.0.1:$port/healthz")" = "ok" ]
wait "$client_pid"
grep -q "team states" "$work/spectator.log"
kill -0 "$server_pid"
stop_process "$server_pid"
summary=$(grep "^dds: drone 'drone0': odometry" "$work/server.log")
echo "$summary"
for kind in non_finite bad_quaternion out_of_range size_mismatch too_many_points bad_layout no_pose; do
  echo "$summary" | grep -qE "$kind [1-9]" || { echo "no $kind refusal counted"; cat "$work/server.log"; exit 1; }
done
echo "$summary" | grep -qE "clouds [1-9]" || { echo "the good cloud was not accepted"; exit 1; }
grep -qE "refused a sample \([a-z_]+\); further ones are counted" "$work/server.log"  # the first refusal, whichever kind best effort delivered first
echo "bad-samples: 1 passed, 0 failed"
