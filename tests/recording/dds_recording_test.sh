#!/usr/bin/env bash
# A recorded session with a drone over DDS (deploy/scenarios/mixed.yaml: drone0 in a
# flockxr-dronesim on loopback domain $7): the recording holds drone0's odometry, clouds and
# commands as CDR with their ROS 2 definitions (ros2msg), which @foxglove/rosmsg2-serialization
# decodes from the file alone.
set -euo pipefail
server="$1"; dronesim="$2"; client="$3"; scenario="$4"; schema="$5"; flatc="$6"; domain="$7"; node="$8"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../dds/common.sh"
start_server --scenario "$scenario" --dds-domain "$domain" --record "$work/rec" --run-for 90
start_dronesim --scenario "$scenario" --domain "$domain"
"$client" --port "$port" --role operator --script "$scenario" --duration 10 --quiet > "$work/operator.log"
kill -INT "$server_pid"
for _ in $(seq 1 100); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
grep -E "recorded [0-9]+ messages" "$work/server.log" || { cat "$work/server.log"; exit 1; }
"$node" "$here/recording_reference_test.mjs" --schema "$schema" --flatc "$flatc" --file "$(ls "$work"/rec/paper_*.mcap)" \
  --expect-cdr /drone0/odom,/drone0/cloud,/drone0/cmd
echo "dds recording: 1 passed, 0 failed"
