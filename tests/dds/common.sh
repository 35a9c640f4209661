# Helpers of the DDS tests (sourced): processes started here are stopped on exit.
source "$(dirname "${BASH_SOURCE[0]}")/../support/processes.sh"

# Starts flockxr-dronesim with the arguments, logging to $work/dronesim.<n>.log; sets $sim_pid.
sim_runs=0
start_dronesim() {
  sim_runs=$((sim_runs + 1))
  "$dronesim" "$@" > "$work/dronesim.$sim_runs.log" 2>&1 &
  sim_pid=$!
  pids+=("$sim_pid")
}

# Stops a process with SIGTERM and waits for it (fails if it does not stop within 5 s).
stop_process() {
  local p="$1"
  kill -TERM "$p" 2>/dev/null || return 0
  for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$p" 2>/dev/null; then echo "process $p did not stop on SIGTERM"; exit 1; fi
  wait "$p" 2>/dev/null || true
}

# Waits up to $2 s for the regular expression $1 in file $3.
wait_for() {
  local pattern="$1" seconds="$2" file="$3"
  for _ in $(seq 1 $((seconds * 10))); do
    grep -qE "$pattern" "$file" 2>/dev/null && return 0
    sleep 0.1
  done
  echo "timed out waiting for '$pattern' in $file"; cat "$file"; return 1
}
