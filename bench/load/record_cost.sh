#!/usr/bin/env bash
# What recording costs a live session: flockxr-load (10 drones at 50 Hz, 10 spectators, one
# operator) without a recording and with one in zstd, lz4 and no compression, interleaved
# round by round so that the machine's load drifts over all four alike.
#
#   bench/load/record_cost.sh [BUILD_DIR] [ROUNDS] [SECONDS] [DRONES] [CLIENTS]
#
# Prints every run (its row, the recording's line and the 1-minute load before it), then the
# median of each column per mode. Recordings go to a temporary directory, removed at the end.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
rounds=${2:-5}
seconds=${3:-20}
drones=${4:-10}
clients=${5:-10}
load_bench=$build/bench/load/flockxr-load
work=$(mktemp -d /tmp/flockxr-record-cost.XXXXXX)
trap 'rm -rf "$work"' EXIT
modes=(off zstd lz4 none)

for r in $(seq "$rounds"); do
  # rotate the order each round: no mode always runs first or after the same one
  for k in 0 1 2 3; do
    mode=${modes[$(((k + r) % 4))]}
    load=$(cut -d' ' -f1 /proc/loadavg)
    args=(--drones "$drones" --clients "$clients" --duration "$seconds")
    [[ "$mode" != off ]] && args+=(--record "$work/$mode" --compression "$mode")
    out=$("$load_bench" "${args[@]}")
    row=$(echo "$out" | grep '^|')
    rec=$(echo "$out" | grep '^# recording' || true)
    echo "round $r $mode load $load $row"
    [[ -n "$rec" ]] && echo "    $rec"
    # mode, state p50, p99, command p50, p99, cpu, bytes/client/s, writer %, MB/min, dropped
    writer=$(echo "$rec" | sed -n 's/.*writer thread \([0-9.]*\)%.*/\1/p')
    mbmin=$(echo "$rec" | sed -n 's/.*dropped, \([0-9.]*\) MB\/min.*/\1/p')
    dropped=$(echo "$rec" | sed -n 's/.* \([0-9]*\) dropped.*/\1/p')
    echo "$row" | awk -F'|' -v m="$mode" -v w="${writer:--}" -v b="${mbmin:--}" -v d="${dropped:--}" -v l="$load" \
      '{ for (i = 2; i <= 9; ++i) gsub(/[ %]/, "", $i); print m, $4, $5, $6, $7, $8, $9, w, b, d, l }' >>"$work/runs"
  done
done

echo
echo "medians over $rounds rounds, ${seconds} s each ($drones drones, $clients clients):"
echo "| recording | state p50 ms | state p99 ms | command p50 ms | command p99 ms | server CPU | writer thread | MB / min | dropped | load |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for mode in "${modes[@]}"; do
  awk -v m="$mode" '$1 == m' "$work/runs" >"$work/m"
  med() { cut -d' ' -f"$1" "$work/m" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }
  range() { cut -d' ' -f"$1" "$work/m" | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { print lo "-" hi }'; }
  if [[ $mode == off ]]; then w=-; b=-; d=-; else w="$(med 8)% ($(range 8))"; b="$(med 9) ($(range 9))"; d=$(range 10); fi
  echo "| $mode | $(med 2) | $(med 3) ($(range 3)) | $(med 4) | $(med 5) ($(range 5)) | $(med 6)% ($(range 6)) | $w | $b | $d | $(range 11) |"
done
