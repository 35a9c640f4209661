#!/usr/bin/env bash
# The tests under sanitizers, each suite in a build directory of its own:
#   asan  with AddressSanitizer + UndefinedBehaviorSanitizer (and leaks), build-asan/: the unit
#         tests of every core, the actor tests (CAF's test coordinator and the real scheduler),
#         the loopback tests (in-process sockets, hostile clients, and flockxr-server with
#         flockxr-client as processes)
#   tsan  with ThreadSanitizer, build-tsan/: the actor tests (test coordinator, real scheduler),
#         over a libcaf_core built from CAF's source under ThreadSanitizer too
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

# The tests of each suite (ctest -R, minus -E); what they run is built by the targets
# flockxr_sanitize_asan and flockxr_sanitize_tsan (tests/CMakeLists.txt).
asan_tests='^(map|planner|control|sim|session|protocol|drone link|drone profile|client|study|server|actors|net):'
# Not run: the programs flown end to end by shell tests, which the sanitizer targets do not
# build (flockxr-study's family and own-scene runs, the demo script's server and client).
asan_excluded='^study: (shared control reaches the goal on every class|a scenario.s own scene)|^net: the demo flies'
tsan_tests='^actors:'

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_init_order=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"

# CAF's source, for the libcaf_core that the tsan suite builds under ThreadSanitizer (see
# cmake/FlockxrSanitizers.cmake): Debian's orig tarball of the installed version, fetched once
# with apt-get from a private deb-src list (the system's apt configuration is not touched) and
# checked against the sha256 of its .dsc. Prints the directory.
caf_source() {
  local dir="$root/build-tsan/caf-0.17.6" apt="$root/build-tsan/caf-apt"
  local tarball=actor-framework_0.17.6.orig.tar.gz
  local sha256=e2bf5bd243f08bb7d8adde197cfe3e6d71314ed3378fe0692f8932f4c3b3928c
  if [ ! -f "$dir/libcaf_core/src/actor_system.cpp" ]; then
    mkdir -p "$apt/lists/partial"
    echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main" \
      > "$apt/sources.list"
    local opts=(-o "Dir::Etc::SourceList=$apt/sources.list" -o Dir::Etc::SourceParts=/nonexistent -o "Dir::State::Lists=$apt/lists")
    apt-get "${opts[@]}" -qq update >&2
    # Only the orig tarball is used; a missing Debian patch tarball is no reason to stop.
    (cd "$apt" && apt-get "${opts[@]}" -qq source --download-only actor-framework=0.17.6-2.1 >&2) || true
    echo "$sha256  $apt/$tarball" | sha256sum --check --quiet >&2 ||
      { echo "sanitize.sh: no CAF 0.17.6 source with the expected sha256 in $apt" >&2; exit 1; }
    mkdir -p "$dir"
    tar -xzf "$apt/$tarball" -C "$dir" --strip-components=1
  fi
  echo "$dir"
}

# run SUITE SANITIZERS TESTS EXCLUDED TARGET [CMAKE_ARGS...]: configure, build, ctest; prints
# the seconds of each.
run() {
  local suite="$1" sanitizers="$2" tests="$3" excluded="$4" target="$5"
  shift 5
  local build="$root/build-$suite" start=$SECONDS
  cmake -S "$root" -B "$build" "${common[@]}" -DFLOCKXR_SANITIZE="$sanitizers" "$@" >/dev/null
  cmake --build "$build" -j "$jobs" --target "$target"
  local built=$SECONDS
  (cd "$build" && ctest -R "$tests" ${excluded:+-E "$excluded"} --output-on-failure -j "$jobs")
  echo "sanitize.sh: $suite ($sanitizers): build $((built - start)) s, tests $((SECONDS - built)) s"
}

for suite in "${suites[@]}"; do
  case "$suite" in
    asan) run asan address,undefined "$asan_tests" "$asan_excluded" flockxr_sanitize_asan ;;
    tsan) caf="$(caf_source)"; run tsan thread "$tsan_tests" "" flockxr_sanitize_tsan -DFLOCKXR_CAF_SOURCE_DIR="$caf" ;;
    *) echo "sanitize.sh: unknown suite '$suite' (asan, tsan)" >&2; exit 2 ;;
  esac
done
