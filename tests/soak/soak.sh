#!/usr/bin/env bash
# The soak: flockxr-server with the fleet scenario (every drone over DDS on loopback domain
# $6), flockxr-dronesim killed (SIGKILL) and restarted every 20 s, and flockxr-soak-clients
# (visitors joining and leaving, two operators handing over, one client that never reads) for
# $5 seconds. Samples the server's RSS and open descriptors every second into $7 (CSV) and
# checks: the server never dies, RSS and descriptors stay bounded (the second half's peak at
# most 32 MiB above the first half's; descriptors below 400), descriptors come back within 16
# of the start once the clients have gone, every drone is live again at the end, and the
# clients' own checks pass (lease consistent, no refused connection).
# Usage: soak.sh SERVER DRONESIM SOAK_CLIENTS SCENARIOS DURATION_S DOMAIN [CSV]
set -euo pipefail
server="$1"; dronesim="$2"; clients="$3"; scenarios="$4"; duration="$5"; domain="$6"
source "$(dirname "$0")/../dds/common.sh"
csv="${7:-$work/soak.csv}"

start_server --scenario "$scenarios/fleet.yaml" --dds-domain "$domain"
start_dronesim --scenario "$scenarios/fleet.yaml" --domain "$domain"
wait_for "drone 'drone2' joined" 30 "$work/server.log"

fds() { ls "/proc/$server_pid/fd" 2>/dev/null | wc -l; }
rss_kib() { awk '/^VmRSS:/ {print $2}' "/proc/$server_pid/status"; }
fds_at_start=$(fds)

"$clients" --port "$port" --visitors 50 --duration "$duration" > "$work/clients.log" 2>&1 &
clients_pid=$!
pids+=("$clients_pid")

echo "t_s,rss_kib,fds,dronesim_runs" > "$csv"
start=$(date +%s)
next_kill=$((start + 20))
kills=0
while kill -0 "$clients_pid" 2>/dev/null; do
  kill -0 "$server_pid" 2>/dev/null || { echo "the server died"; tail -50 "$work/server.log"; exit 1; }
  now=$(date +%s)
  echo "$((now - start)),$(rss_kib),$(fds),$sim_runs" >> "$csv"
  if [ "$now" -ge "$next_kill" ]; then
    kill -KILL "$sim_pid"; wait "$sim_pid" 2>/dev/null || true
    kills=$((kills + 1))
    sleep 2
    start_dronesim --scenario "$scenarios/fleet.yaml" --domain "$domain"
    next_kill=$((now + 20))
  fi
  sleep 1
done
wait "$clients_pid" || { echo "the soak's clients failed:"; cat "$work/clients.log"; exit 1; }
cat "$work/clients.log"

# Descriptors come back once the clients are gone (closed sockets, no leak).
fds_after=$(fds)
for _ in $(seq 1 50); do
  [ "$fds_after" -le $((fds_at_start + 16)) ] && break
  sleep 0.1; fds_after=$(fds)
done
# Every kill lost the drones and every restart brought them back; all are live at the end
# (the last restart may be a few seconds old).
last_state() { grep -E "drone '$1' (joined|rejoined|lost)" "$work/server.log" | tail -1; }
for d in drone0 drone1 drone2; do
  for _ in $(seq 1 200); do case "$(last_state "$d")" in *lost*) sleep 0.1 ;; *) break ;; esac; done
  case "$(last_state "$d")" in *lost*) echo "$d is lost at the end: $(last_state "$d")"; exit 1 ;; esac
done
rejoins=$(grep -c "drone 'drone0' rejoined" "$work/server.log" || true)
echo "soak: dronesim killed $kills times, drone0 rejoined $rejoins times"
[ "$rejoins" -ge "$kills" ] || { echo "drone0 rejoined $rejoins times after $kills kills"; exit 1; }
stop_process "$sim_pid"
stop_process "$server_pid"

awk -F, -v start_fds="$fds_at_start" -v after="$fds_after" 'NR > 1 {
    n++; t[n] = $1; rss[n] = $2; fd[n] = $3; if ($3 > max_fd) max_fd = $3 }
  END {
    half = int(n / 2)
    for (i = 1; i <= n; i++) if (i <= half) { if (rss[i] > first) first = rss[i] } else if (rss[i] > second) second = rss[i]
    printf "soak: %d samples, RSS peak %.1f MiB (first half) / %.1f MiB (second half), descriptors %d at start, peak %d, %d after\n",
      n, first / 1024, second / 1024, start_fds, max_fd, after
    bad = 0
    if (second > first + 32 * 1024) { print "RSS grew by more than 32 MiB"; bad = 1 }
    if (max_fd >= 400) { print "descriptors reached " max_fd; bad = 1 }
    if (after > start_fds + 16) { print "descriptors did not come back: " after; bad = 1 }
    exit bad }' "$csv"
echo "soak: 1 passed, 0 failed"
