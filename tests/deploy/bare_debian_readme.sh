#!/usr/bin/env bash
# The README's two commands on a bare Debian 12: the committed tree of the checkout $1 (git
# archive HEAD: no build output, no node_modules) unpacked into a fresh debian:12 container
# (the base image the container test makes with debootstrap --variant=minbase where no registry
# is reachable), then `scripts/demo.sh` until its headless operator reaches the goal, then
# `scripts/test.sh` with the remaining arguments (ctest's; the container test cannot run inside
# a container: pass -LE container at least). Host network (these machines have no bridge).
# Optional: FLOCKXR_CCACHE_DIR, a host ccache directory the build uses (a faster rerun).
# Behind a TLS-intercepting proxy the host's CA additions (/usr/local/share/ca-certificates)
# reach npm as NODE_EXTRA_CA_CERTS, as the README says. Not a ctest test (25-60 min on 2 cores).
#   tests/deploy/bare_debian_readme.sh . -LE "container|sanitize|fuzz"
set -euo pipefail
src="$(cd "$1" && pwd)"; shift
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/docker_env.sh"
name="flockxr-bare-$$"
finish() {
  local rc=$?
  docker rm -f "$name" >/dev/null 2>&1 || true
  stop_docker
  exit $rc
}
trap finish EXIT
ensure_docker
ensure_base_image
docker run --rm --network host debian:12 sh -c '! command -v make && ! command -v cmake && ! command -v node && ! command -v g++ && ! command -v chromium' \
  || { echo "debian:12 is not bare"; exit 1; }

mounts=()
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  mounts+=(-v /usr/local/share/ca-certificates:/host-ca:ro)
fi
if [ -n "${FLOCKXR_CCACHE_DIR:-}" ]; then
  mounts+=(-v "$FLOCKXR_CCACHE_DIR:/ccache" -e CCACHE_DIR=/ccache -e CCACHE_BASEDIR=/src)
fi
docker create --name "$name" --network host -i "${mounts[@]}" -w /src debian:12 bash -c '
  set -euo pipefail
  mkdir -p /src && tar -x -C /src
  if ls /host-ca/*.crt >/dev/null 2>&1; then cat /host-ca/*.crt > /tmp/ca.pem; export NODE_EXTRA_CA_CERTS=/tmp/ca.pem; fi
  start=$(date +%s)
  ./scripts/demo.sh > /tmp/demo.log 2>&1 &
  demo=$!
  for _ in $(seq 1 3600); do
    grep -q "The server keeps running" /tmp/demo.log && break
    kill -0 "$demo" 2>/dev/null || break
    sleep 1
  done
  kill -TERM "$demo" 2>/dev/null || true
  wait "$demo" || true
  pkill -f build/server/flockxr-server || true
  grep -q "reached the goal" /tmp/demo.log || { tail -40 /tmp/demo.log; echo "bare Debian: demo.sh did not reach the goal"; exit 1; }
  echo "bare Debian: demo.sh installed, built and reached the goal in $(( $(date +%s) - start )) s"
  start=$(date +%s)
  ./scripts/test.sh "$@"
  echo "bare Debian: test.sh $* passed in $(( $(date +%s) - start )) s"
' bash "$@" > /dev/null
git -C "$src" archive HEAD | docker start -ai "$name"
