#!/usr/bin/env bash
# Installs what the tests need, builds everything into build/ and runs every test with ctest.
# Extra arguments go to ctest, e.g. `scripts/test.sh -LE container` (all but the container test)
# or `scripts/test.sh -R browser`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${FLOCKXR_JOBS:-$(nproc)}" "$@"
