# Process helpers of the shell tests and benchmarks (sourced): a work folder and the processes
# started here are removed and stopped on exit. start_server needs $server.
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# Starts flockxr-server with the remaining arguments; sets $server_pid and $port.
start_server() {
  "$server" --address 127.0.0.1 --port 0 "$@" > "$work/server.log" 2>&1 &
  server_pid=$!
  pids+=("$server_pid")
  port=""
  for _ in $(seq 1 100); do
    port=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/server.log" | head -1 | cut -d: -f3 || true)
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { echo "the server did not start"; cat "$work/server.log"; exit 1; }
}

