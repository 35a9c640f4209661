#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang into build-fuzz/ and runs each for
# SECONDS (default 30) on its corpus: the seeds in tests/fuzz/corpus/<target>/ and what
# earlier runs found in build-fuzz/corpus/<target>/ (new inputs land there, never in the
# tree). Prints executions, exec/s, coverage and corpus size per target; fails on any crash,
# leak, undefined behaviour, timeout (an input taking > 25 s: a hang rather than a loaded
# machine) or out-of-memory (> 2 GB).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     targets: protocol dds_sample scenario server_config http_routes
#
# FLOCKXR_FUZZ_PARALLEL=N runs N targets at once (default 1); FLOCKXR_JOBS the build's jobs.
# A crashing input is kept as build-fuzz/artifacts/<target>/crash-<sha1>; replay it with
# build-fuzz/tests/fuzz/flockxr_fuzz_<target> <file>.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-30}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(protocol dds_sample scenario server_config http_routes)
parallel="${FLOCKXR_FUZZ_PARALLEL:-1}"
jobs="${FLOCKXR_JOBS:-$(nproc)}"
build="$root/build-fuzz"

# clang and its sanitizer runtimes (libFuzzer among them) from Debian, installed here when
# missing: only the fuzzers need them (install-deps.sh stays what the image's build needs).
fuzz_packages=(clang libclang-rt-14-dev)
missing=()
for p in "${fuzz_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "fuzz.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# -O1 -g1 (line tables for the reports) without NDEBUG: the assertions of flatbuffers and
# Eigen stay on while fuzzing.
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DFLOCKXR_BUILD_FUZZERS=ON -DFLOCKXR_BUILD_WEB=OFF -DFLOCKXR_BUILD_BROWSER_TESTS=OFF -DFLOCKXR_BUILD_BENCH=OFF \
  -DFLOCKXR_FUZZ_TESTS=OFF -DFLOCKXR_SANITIZER_TESTS=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/flockxr_fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

# run_one TARGET: one fuzzer for $seconds; its log in build-fuzz/logs/<target>.log, "ok" or
# "FAILED" in <target>.status.
run_one() {
  local t="$1" dict="$root/tests/fuzz/$1.dict"
  local extra=()
  [ -f "$dict" ] && extra+=("-dict=$dict")
  if "$build/tests/fuzz/flockxr_fuzz_$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" "${extra[@]}" \
    "$build/corpus/$t" "$root/tests/fuzz/corpus/$t" >"$build/logs/$t.log" 2>&1; then
    echo ok >"$build/logs/$t.status"
  else
    echo FAILED >"$build/logs/$t.status"
  fi
}

# summary TARGET STATUS: one line from the fuzzer's final figures.
summary() {
  local t="$1" status="$2" log="$build/logs/$1.log"
  local done execs rate
  done="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")"
  local cov ft corp
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done")"
  corp="$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$done")"
  printf '%-14s %-6s execs %-10s exec/s %-7s cov %-6s ft %-7s corpus %s\n' "$t" "$status" "${execs:-?}" "${rate:-?}" \
    "${cov:-?}" "${ft:-?}" "${corp:-?}"
}

for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t" "$build/logs"
  rm -f "$build/logs/$t.status"
done
# At most $parallel fuzzers at once.
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  run_one "$t" &
done
wait

failed=0
echo "fuzz.sh: ${seconds} s per target (logs in build-fuzz/logs/)"
for t in "${targets[@]}"; do
  status="$(cat "$build/logs/$t.status" 2>/dev/null || echo FAILED)"
  summary "$t" "$status"
  if [ "$status" != ok ]; then
    failed=1
    grep -E 'ERROR: |runtime error|==ERROR|SUMMARY|Test unit written|deadly signal' "$build/logs/$t.log" | head -8 | sed 's/^/    /'
  fi
done
exit "$failed"
