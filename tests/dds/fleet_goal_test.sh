#!/usr/bin/env bash
# flockxr-server and flockxr-dronesim as separate processes on the loopback DDS domain $5:
# all three drones of the paper's scenario fly in the dronesim, every drone in link profile $7
# (ros2, mavros or px4; default ros2); a headless operator plays the scenario's script and the
# team must reach the goal. An independent reader of drone0's command topic checks the heading
# of every command (toward the commanded motion).
#   mavros: MAVROS' topic names, clouds published in a camera's optical frame that the
#           scenario's static transform moves into the body.
#   px4:    px4_msgs in NED; the simulated PX4s start disarmed: an operator's arm is refused,
#           an admin arms them and switches them to offboard through the protocol, their
#           answers reach the admin; when the server stops, its heartbeat stops and every drone
#           must leave offboard (PX4's failsafe).
set -euo pipefail
server="$1"; dronesim="$2"; client="$3"; scenarios="$4"; domain="$5"; probe="$6"; profile="${7:-ros2}"
source "$(dirname "$0")/common.sh"

scenario="$scenarios/paper.yaml"
fleet="$work/fleet.yaml"
sim_args=()
case "$profile" in
  ros2)
    sed "s|^base: paper.yaml|base: $scenarios/paper.yaml|" "$scenarios/fleet.yaml" > "$fleet"
    cmd_topic=rt/drone0/cmd; probe_mode="" ;;
  mavros)
    optical='frames: {clouds: [{frame_id: camera_depth_optical_frame, translation_m: [0.1, 0.0, 0.05], rpy_deg: [-90, 0, -90]}]}'
    sed -e "s|^base: paper.yaml|base: $scenarios/paper.yaml|" -e "s|link: dds}|link: dds, profile: mavros, $optical}|" \
      "$scenarios/fleet.yaml" > "$fleet"
    cmd_topic=rt/drone0/mavros/setpoint_trajectory/local; probe_mode="" ;;
  px4)
    sed -e "s|^base: paper.yaml|base: $scenarios/paper.yaml|" -e "s|link: dds}|link: dds, profile: px4}|" \
      "$scenarios/fleet.yaml" > "$fleet"
    cmd_topic=rt/drone0/fmu/in/trajectory_setpoint; probe_mode=px4 ;;
  *) echo "unknown profile $profile"; exit 2 ;;
esac
[ "$(grep -c "profile: $profile" "$fleet")" -eq 3 ] || [ "$profile" = ros2 ] || { echo "the scenario was not rewritten"; exit 1; }

start_server --scenario "$fleet" --dds-domain "$domain" --run-for 150
grep -q "0 simulated drones and 3 over DDS" "$work/server.log"
grep -q "drone 'drone0' ($profile)" "$work/server.log"
start_dronesim --scenario "$fleet" --domain "$domain"
for id in drone0 drone1 drone2; do wait_for "drone '$id' joined" 20 "$work/server.log"; done
if [ "$profile" = px4 ]; then
  "$client" --port "$port" --role operator --drone-action drone0:arm --duration 2 > "$work/operator_arm.log"
  grep -q "error Unauthorized: only an admin may arm a drone or switch its mode" "$work/operator_arm.log" \
    || { cat "$work/operator_arm.log"; echo "an operator's arm was not refused"; exit 1; }
  grep -q "PX4 command" "$work/dronesim.1.log" && { echo "the operator's arm reached PX4"; exit 1; }
  actions=()
  for id in drone0 drone1 drone2; do actions+=(--drone-action "$id:arm" --drone-action "$id:offboard"); done
  "$client" --port "$port" --role admin "${actions[@]}" --duration 3 > "$work/admin.log"
  cat "$work/admin.log"
  for id in drone0 drone1 drone2; do
    grep -q "drone report: $id: PX4 accepted mode change" "$work/admin.log" || { echo "no answer from $id's PX4"; exit 1; }
    grep -q "drone report: $id: PX4 armed, mode offboard" "$work/admin.log" || { echo "$id is not armed in offboard"; exit 1; }
  done
fi
"$probe" "$domain" "$cmd_topic" 25 50 $probe_mode > "$work/probe.log" 2>&1 &
probe_pid=$!
pids+=("$probe_pid")

"$client" --port "$port" --role operator --script "$scenario" --duration 100 --record "$work/team.csv" --quiet > "$work/operator.log"
grep -q "reached the goal" "$work/operator.log" || { cat "$work/operator.log"; tail -20 "$work/server.log"; exit 1; }
wait "$probe_pid" || { cat "$work/probe.log"; echo "the commands' heading is wrong"; exit 1; }
cat "$work/probe.log"

stop_process "$server_pid"
if [ "$profile" = px4 ]; then
  # The heartbeat stopped with the server: every simulated PX4 leaves offboard and holds.
  for id in drone0 drone1 drone2; do wait_for "'$id' PX4 left offboard" 5 "$work/dronesim.1.log"; done
fi
stop_process "$sim_pid"
cat "$work/server.log" | grep "^dds:" || true
grep -q "drone 'drone0': odometry [1-9][0-9]*, clouds [1-9]" "$work/server.log"
# A cloud that arrives before the drone's first odometry has no pose (no_pose); nothing else is refused.
if grep -E "^dds: drone .*refused [1-9]" "$work/server.log" | grep -vqE "refused ([0-9]+) \(no_pose \1\)$"; then
  echo "valid samples were refused"; exit 1
fi
grep -q "command latency" "$work/dronesim.1.log"
if [ "$profile" = px4 ]; then grep -q "'drone0': .*PX4 armed, left offboard 1 times" "$work/dronesim.1.log"; fi
echo "fleet-goal ($profile): 1 passed, 0 failed"
