#!/usr/bin/env bash
# The demo's run (scripts/demo-session.sh, what scripts/demo.sh runs once built) on a user's own
# scenario: a file named `mine` that derives from paper.yaml with another world and goal and no
# operator script. The session must be named after the file's `name:`, the headless operator
# must join it, fly the operator model (not paper.yaml's script) and reach this file's goal.
set -euo pipefail
server="$1"; client="$2"; scenarios="$3"
root="$(cd "$(dirname "$0")/../.." && pwd)"
source "$root/tests/support/processes.sh"
cat > "$work/my-room.yaml" <<YAML
base: $scenarios/paper.yaml
name: mine
goal: [3.5, -1.0, 1.0]
world:
  boxes: [{min: [1.8, 0.3, 0.0], max: [2.2, 1.5, 2.0]}]
  cylinders: [{center: [2.4, -2.4], radius_m: 0.3}]
operator: {steps: ~}
YAML
FLOCKXR_SERVER="$server" FLOCKXR_CLIENT="$client" stdbuf -oL "$root/scripts/demo-session.sh" \
  --scenario "$work/my-room.yaml" --address 127.0.0.1 --port 0 --run-for 100 > "$work/demo.log" 2>&1 &
pids+=("$!")
for _ in $(seq 1 900); do
  grep -q "The server keeps running" "$work/demo.log" && break
  sleep 0.1
done
fail() { echo "demo: $1"; grep -v "^t=" "$work/demo.log"; exit 1; }
grep -q "The server keeps running" "$work/demo.log" || fail "the operator did not finish within 90 s"
grep -q "^flockxr-server: session 'mine' with 3 simulated drones" "$work/demo.log" || fail "the session is not named mine"
grep -q "^joined session 'mine' as operator" "$work/demo.log" || fail "the operator did not join mine"
grep -q "^operator: the operator model (.*my-room.yaml has no operator script), to the goal (3.5, -1, 1)" "$work/demo.log" ||
  fail "the operator is not the operator model toward this file's goal"
grep -q "^summary: .*, reached the goal$" "$work/demo.log" || fail "the operator did not reach the goal"
if grep -q "paper" <(grep -v "^flockxr-server: session 'mine' with" "$work/demo.log"); then fail "paper named"; fi
echo "demo: the own scenario's session flown by the operator model to its goal"
