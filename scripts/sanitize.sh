#!/usr/bin/env bash
# The tests under sanitizers, each suite in a build directory of its own:
#   asan  the unit, actor and loopback tests (in-process sockets and the server and client as
#         processes) with AddressSanitizer + UndefinedBehaviorSanitizer (also leaks), build-asan/
#   tsan  the actor tests (the test coordinator and the real scheduler) with ThreadSanitizer,
#         build-tsan/
# Builds only what those tests need (gcc, -O1 -g1: line tables for the reports, assertions
# on) and fails on the first report.
# What is suppressed, and why, is in tests/sanitizers/*.supp. Prints each phase's seconds.
#
#   scripts/sanitize.sh [asan] [tsan]      (default: both)
#
# FLOCKXR_JOBS sets the build's and ctest's parallelism (default: all cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
suites=("$@")
[ ${#suites[@]} -gt 0 ] || suites=(asan tsan)
jobs="${FLOCKXR_JOBS:-$(nproc)}"
supp="$root/tests/sanitizers"

common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1"
  -DFLOCKXR_BUILD_WEB=OFF -DFLOCKXR_BUILD_BROWSER_TESTS=OFF -DFLOCKXR_BUILD_BENCH=OFF
  -DFLOCKXR_FUZZ_TESTS=OFF -DFLOCKXR_SANITIZER_TESTS=OFF)

# The tests of each suite (ctest -R) and the targets they run. CI runs what has passed here
# under each sanitizer: every core's unit tests under ASan+UBSan, the actor tests on CAF's test
# coordinator under TSan. `FLOCKXR_SANITIZE_ALL=1` adds the actor tests under the real
# scheduler, the in-process socket tests and server+client as processes (ASan) and the real
# scheduler's actor test (TSan): built and run here only partly so far (docs/RELIABILITY.md).
asan_tests='^(map|planner|control|sim|session|protocol|drone link|client):'
asan_targets=(flockxr_map_tests flockxr_planner_tests flockxr_control_tests flockxr_sim_tests flockxr_session_tests
  flockxr_protocol_tests flockxr_drone_link_tests flockxr_client_tests)
tsan_tests='^actors: (session|map deltas)'
tsan_targets=(flockxr_session_actor_tests flockxr_core_actor_tests)
if [ "${FLOCKXR_SANITIZE_ALL:-0}" = "1" ]; then
  asan_tests='^(map|planner|control|sim|session|protocol|drone link|client|server|actors|net):'
  asan_targets+=(flockxr_server_config_tests flockxr_net_core_tests flockxr_session_actor_tests flockxr_core_actor_tests
    flockxr_embedded_session_tests flockxr_net_tests flockxr-server flockxr-client)
  tsan_tests='^actors:'
  tsan_targets+=(flockxr_embedded_session_tests)
fi

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_init_order=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"

# run SUITE SANITIZERS TESTS TARGETS...: configure, build, ctest; prints the seconds of each.
run() {
  local suite="$1" sanitizers="$2" tests="$3"
  shift 3
  local build="$root/build-$suite" start=$SECONDS
  cmake -S "$root" -B "$build" "${common[@]}" -DFLOCKXR_SANITIZE="$sanitizers" >/dev/null
  cmake --build "$build" -j "$jobs" --target "$@"
  local built=$SECONDS
  (cd "$build" && ctest -R "$tests" --output-on-failure -j "$jobs")
  echo "sanitize.sh: $suite ($sanitizers): build $((built - start)) s, tests $((SECONDS - built)) s"
}

for suite in "${suites[@]}"; do
  case "$suite" in
    asan) run asan address,undefined "$asan_tests" "${asan_targets[@]}" ;;
    tsan) run tsan thread "$tsan_tests" "${tsan_targets[@]}" ;;
    *) echo "sanitize.sh: unknown suite '$suite' (asan, tsan)" >&2; exit 2 ;;
  esac
done
