#!/usr/bin/env bash
# A scripted session recorded: flockxr-server --record on 127.0.0.1 (a free port), flockxr-client
# flies the paper scenario's operator script to the goal with --metrics, the server stops on
# SIGINT (which closes the recording), then flockxr-experiment --from-recording reads the file.
# Both must take the same samples, and then its table.csv must equal the client's metrics CSV to
# the last digit; its trace has one row per sample, and its plots are written.
set -euo pipefail
server="$1"; client="$2"; experiment="$3"; scenario="$4"
source "$(dirname "$0")/../support/processes.sh"
start_server --scenario "$scenario" --record "$work/recordings" --run-for 170
pid=$server_pid

"$client" --port "$port" --role operator --script "$scenario" --duration 120 --metrics "$work/metrics.csv" --quiet \
  > "$work/operator.log" 2>&1 || { cat "$work/operator.log"; exit 1; }
grep -q "reached the goal" "$work/operator.log" || { cat "$work/operator.log"; exit 1; }

kill -INT "$pid"
for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then echo "the server did not stop on SIGINT"; cat "$work/server.log"; exit 1; fi
grep -q "flockxr-server: recorded [0-9]* messages" "$work/server.log" || { cat "$work/server.log"; exit 1; }
recordings=("$work"/recordings/*.mcap)
[ "${#recordings[@]}" = 1 ] && [ -s "${recordings[0]}" ] || { echo "expected one recording:"; ls -l "$work/recordings"; exit 1; }
recording="${recordings[0]}"

"$experiment" --from-recording "$recording" --out "$work/analysis" > "$work/analysis.log" 2>&1 ||
  { cat "$work/analysis.log"; exit 1; }
samples() { sed -n 's/^metrics: \([0-9]*\) samples.*/\1/p' "$1"; }
client_samples="$(samples "$work/operator.log")"
recording_samples="$(samples "$work/analysis.log")"
[ -n "$client_samples" ] && [ -n "$recording_samples" ] || { cat "$work/operator.log" "$work/analysis.log"; exit 1; }
side_by_side() {
  echo "samples: client $client_samples, recording $recording_samples"
  printf '%-28s %-22s %s\n' metric "client --metrics" "--from-recording"
  join -t, <(tail -n +2 "$work/metrics.csv") <(tail -n +2 "$work/analysis/table.csv") | tr , ' ' |
    while read -r name a b; do printf '%-28s %-22s %s\n' "$name" "$a" "$b"; done
}
side_by_side

# The same team states make the same table to the last digit. The counts could differ only if
# the client's send queue had put a control status before a team state still waiting, or merged
# two team states for a slow reader; on loopback its socket never backs up that far (every run
# so far took the same samples), so a difference is a failure here, with both tables printed.
[ "$client_samples" = "$recording_samples" ] ||
  { echo "FAIL: the client took $client_samples samples, the recording gives $recording_samples"; exit 1; }
cmp -s "$work/metrics.csv" "$work/analysis/table.csv" ||
  { echo "FAIL: the same $client_samples samples, different tables"; diff "$work/metrics.csv" "$work/analysis/table.csv" || true; exit 1; }
grep -q "^reached_goal,1$" "$work/analysis/table.csv" || { echo "FAIL: the recording's run did not reach the goal"; exit 1; }

# One trace row per sample, under the experiment's trace header.
[ "$(head -1 "$work/analysis/trace.csv" | cut -d, -f1-3)" = "t_s,bar_x,bar_y" ] || { head -2 "$work/analysis/trace.csv"; exit 1; }
rows=$(( $(wc -l < "$work/analysis/trace.csv") - 1 ))
[ "$rows" = "$recording_samples" ] || { echo "FAIL: trace.csv has $rows rows for $recording_samples samples"; exit 1; }
for f in trajectories.svg obstacle_distance.svg inter_agent_distance.svg; do
  grep -q "<svg" "$work/analysis/$f" || { echo "FAIL: no $f"; exit 1; }
done

# A recording cut short (the first half of the file) is refused with the command that repairs it.
head -c "$(( $(stat -c %s "$recording") / 2 ))" "$recording" > "$work/torn.mcap"
if "$experiment" --from-recording "$work/torn.mcap" --out "$work/torn" 2> "$work/torn.log"; then
  echo "FAIL: a torn recording was analysed"; exit 1
fi
grep -q "flockxr-server --recover $work/torn.mcap" "$work/torn.log" || { cat "$work/torn.log"; exit 1; }
# ... and what that command makes of it is analysed: the first part of the flight, short of the goal.
"$server" --recover "$work/torn.mcap" > "$work/recover.log" 2>&1 || { cat "$work/recover.log"; exit 1; }
"$experiment" --from-recording "$work/torn.recovered.mcap" --out "$work/torn" > "$work/torn.log" 2>&1 ||
  { cat "$work/recover.log" "$work/torn.log"; exit 1; }
torn_samples="$(samples "$work/torn.log")"
[ "$torn_samples" -gt 0 ] && [ "$torn_samples" -lt "$recording_samples" ] && grep -q "did NOT reach the goal" "$work/torn.log" ||
  { echo "FAIL: the recovered half of the recording"; cat "$work/torn.log"; exit 1; }
echo "from-recording: 1 passed, 0 failed"
