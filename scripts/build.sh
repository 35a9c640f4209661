#!/usr/bin/env bash
# Configures and builds FlockXR into build/ (Release). Extra arguments go to cmake --build,
# e.g. `--target flockxr-experiment`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${FLOCKXR_JOBS:-$(nproc)}"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release ${FLOCKXR_CMAKE_ARGS:-} >/dev/null
cmake --build "$root/build" -j "$jobs" "$@"
