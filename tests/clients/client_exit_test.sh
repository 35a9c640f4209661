#!/usr/bin/env bash
# flockxr-client's two exits a newcomer met (issue 17), over 127.0.0.1 on free ports:
#  - refused by the server (no such session, a wrong or a missing token) it prints the error and
#    exits 3 at once with the reason, not after --duration with 0; a join that is accepted
#    still stays until --duration ends and exits 0;
#  - against a TLS server without --tls it says that the server may speak TLS and that --tls
#    exists, and exits 1; with --tls it joins.
set -euo pipefail
server="$1"; client="$2"; scenario="$3"
source "$(dirname "$0")/../support/processes.sh"
now() { date +%s.%N; }
fail() { echo "$1"; cat "$work/out.log" "$work/err.log" 2>/dev/null; exit 1; }

cat > "$work/server.yaml" <<YAML
sessions: [{name: paper, scenario: $scenario, tokens: {operator: s3cret}, open: [spectator]}]
YAML
start_server --config "$work/server.yaml" --run-for 60

# refused WHY ARGS...: the client exits 3 within 5 s of its 30 s, printing the error and the reason.
refused() {
  local why="$1" started rc=0; shift
  started=$(now)
  "$client" --port "$port" --duration 30 "$@" > "$work/out.log" 2> "$work/err.log" || rc=$?
  local took; took=$(awk -v a="$started" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
  [ "$rc" -eq 3 ] || fail "$*: exit $rc after $took s, not 3"
  awk -v t="$took" 'BEGIN { exit !(t < 5) }' || fail "$*: refused, but it stayed $took s"
  grep -qF "error Unauthorized: $why" "$work/out.log" || fail "$*: no error line '$why'"
  grep -qF "flockxr-client: the server refused to join session" "$work/err.log" || fail "$*: no reason on stderr"
  grep -qF "$why" "$work/err.log" || fail "$*: the reason on stderr lacks '$why'"
  grep -q "^summary: .*refused by the server$" "$work/out.log" || fail "$*: no summary"
  echo "refused in $took s (exit 3): $*"
}
refused "no session named 'nope'" --session nope
refused "wrong or missing token for the operator role" --role operator --token wrong
refused "wrong or missing token for the operator role" --role operator
refused "the admin role is closed" --role admin

# Accepted: stays for its duration, exit 0.
rc=0
"$client" --port "$port" --role operator --token s3cret --take-control --duration 2 > "$work/out.log" 2> "$work/err.log" || rc=$?
[ "$rc" -eq 0 ] || fail "the operator with its token: exit $rc"
grep -q "joined session 'paper' as operator" "$work/out.log" || fail "the operator with its token did not join"
grep -q "control: held by" "$work/out.log" || fail "the operator with its token did not get control"
grep -q "time is up" "$work/out.log" || fail "the operator with its token did not stay"
# A refusal after the join (a spectator asking for control) is not a refused join.
rc=0
"$client" --port "$port" --role spectator --take-control --duration 2 > "$work/out.log" 2> "$work/err.log" || rc=$?
[ "$rc" -eq 0 ] || fail "the spectator asking for control: exit $rc"
grep -q "error Unauthorized: spectators cannot take control" "$work/out.log" || fail "the spectator was not refused control"

# A TLS server: without --tls the client says the server may speak TLS and names --tls.
"$server" --address 127.0.0.1 --port 0 --tls-self-signed --scenario "$scenario" --run-for 60 > "$work/tls.log" 2>&1 &
pids+=("$!")
for _ in $(seq 1 100); do grep -q 'https://127.0.0.1:[0-9]' "$work/tls.log" && break; sleep 0.1; done  # start_server reads http:// only
tls_port=$(grep -o 'https://127.0.0.1:[0-9]*' "$work/tls.log" | head -1 | cut -d: -f3 || true)
[ -n "$tls_port" ] || { echo "the TLS server did not start"; cat "$work/tls.log"; exit 1; }
rc=0
"$client" --port "$tls_port" --duration 5 > "$work/out.log" 2> "$work/err.log" || rc=$?
[ "$rc" -eq 1 ] || fail "plain WebSocket to a TLS server: exit $rc, not 1"
grep -q "WebSocket handshake failed: .*the server may speak TLS: try --tls" "$work/err.log" || fail "no word of TLS and --tls"
echo "plain WebSocket to a TLS server: $(cat "$work/err.log")"
rc=0
"$client" --port "$tls_port" --tls --duration 1 --quiet > "$work/out.log" 2> "$work/err.log" || rc=$?
[ "$rc" -eq 0 ] && grep -q "joined session" "$work/out.log" || fail "--tls did not join the TLS server (exit $rc)"
echo "client exits: 8 passed, 0 failed"
