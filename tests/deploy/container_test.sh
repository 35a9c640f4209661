#!/usr/bin/env bash
# The containers for real: builds deploy/Dockerfile from the checkout ($1) on the bare debian:12
# (made with debootstrap where no registry is reachable, kept between runs), proves the build
# stage is install-deps.sh + build.sh on that bare Debian (nothing pre-installed; a second
# install-deps.sh there is silent), then starts the server and the fleet containers on the
# host network (DDS on loopback, domain $3) and checks: both healthy, /healthz, the web client
# over https, every drone of the fleet live on the server over DDS between the containers (a
# spectator, flockxr-client $2, reads the TeamState over the protocol), the runtime image's
# libraries all found and no build input in it, and a clean stop. Then the same under
# deploy/compose.yaml on a compose network (the fleet finds the server by its service name):
# Compose v2 where the machine has it, else Debian 12's docker-compose 1.29 (installed here).
# Prints the timings. Starts and stops its own dockerd (by PID) where none runs; removes its
# containers and the compose project.
set -euo pipefail
src="$(cd "$1" && pwd)"; client="$2"; domain="$3"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/docker_env.sh"
source "$here/../support/processes.sh"

tag="flockxr:test"
name="flockxr-test-$$"
containers=()
compose=()
project="flockxr-test-$$"
finish() {
  local rc=$?
  for c in "${containers[@]}"; do docker rm -f "$c" >/dev/null 2>&1 || true; done
  [ ${#compose[@]} -eq 0 ] || "${compose[@]}" down --timeout 5 >/dev/null 2>&1 || true
  stop_docker
  cleanup
  exit $rc
}
trap finish EXIT
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
fail() { echo "container test: $*" >&2; for c in "${containers[@]}"; do echo "--- docker logs $c"; docker logs "$c" 2>&1 | tail -40; done; exit 1; }

ensure_docker
t=$(now); ensure_base_image; echo "base image debian:12 ready in $(since "$t") s"

# The bare Debian 12: none of what install-deps.sh installs is there before it runs.
docker run --rm --network host debian:12 sh -c '! command -v make && ! command -v cmake && ! command -v node && ! command -v g++' >/dev/null \
  || fail "debian:12 is not bare (make, cmake, node or g++ found): the build stage would not prove install-deps.sh"

# Behind a TLS-intercepting proxy npm needs its CA: the host's own additions (Debian keeps them
# in /usr/local/share/ca-certificates), as the optional build argument (docs/DEPLOY.md).
build_args=(--network host -f "$src/deploy/Dockerfile")
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  build_args+=(--build-arg "FLOCKXR_EXTRA_CA_CERTS=$(cat /usr/local/share/ca-certificates/*.crt)")
fi
old_image="$(docker image inspect -f '{{.Id}}' "$tag" 2>/dev/null || true)"
old_build="$(docker image inspect -f '{{.Id}}' "$tag-build" 2>/dev/null || true)"
t=$(now)
nice -n 10 docker build -q "${build_args[@]}" --target build -t "$tag-build" "$src" > "$work/build-stage.log" 2>&1 \
  || { cat "$work/build-stage.log"; fail "the build stage failed"; }
nice -n 10 docker build -q "${build_args[@]}" -t "$tag" "$src" > "$work/build.log" 2>&1 \
  || { cat "$work/build.log"; fail "the image build failed"; }
echo "image built in $(since "$t") s"
# Keep only this build's images: the previous run's would pile up under vfs (their layers
# shared with this build stay, as parents of these).
current="$(docker image inspect -f '{{.Id}}' "$tag" "$tag-build" | tr '\n' ' ')"
for old in $old_image $old_build; do
  grep -q "$old" <<< "$current" || docker rmi "$old" >/dev/null 2>&1 || true
done

# install-deps.sh on the Debian it has just installed: quiet and quick.
t=$(now)
out="$(docker run --rm --network host "$tag-build" ./scripts/install-deps.sh --no-browser 2>&1)" \
  || fail "install-deps.sh failed on its second run: $out"
[ -z "$out" ] || fail "install-deps.sh is not quiet when everything is installed: $out"
echo "install-deps.sh, second run: $(since "$t") s, silent"

# The runtime image: every library found, no compiler, no Node, no browser, no build input.
missing="$(docker run --rm --entrypoint sh "$tag" -c 'ldd /usr/local/bin/flockxr-server /usr/local/bin/flockxr-dronesim | grep "not found" || true')"
[ -z "$missing" ] || fail "libraries missing in the runtime image: $missing"
docker run --rm --entrypoint sh "$tag" -c '! command -v node && ! command -v g++ && ! command -v chromium && [ -f /usr/share/flockxr/web/index.html ]' >/dev/null \
  || fail "the runtime image holds a build tool or lacks the web client"
! docker history --no-trunc "$tag" | grep -q "CERTIFICATE" || fail "a certificate is in the runtime image's history"
docker image ls "$tag" --format 'runtime image: {{.Size}}'

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
dds=(-e FLOCKXR_DDS_DOMAIN="$domain" -e FLOCKXR_DDS_INTERFACE=lo -e FLOCKXR_DDS_PEERS=127.0.0.1)
health() { docker inspect -f '{{.State.Health.Status}}' "$1" 2>/dev/null || echo gone; }
wait_healthy() {
  local _
  for _ in $(seq 1 120); do
    [ "$(health "$1")" = "healthy" ] && return 0
    [ "$(docker inspect -f '{{.State.Running}}' "$1" 2>/dev/null)" = "true" ] || fail "$1 stopped"
    sleep 0.5
  done
  fail "$1 is $(health "$1") after 60 s"
}

t=$(now)
docker run -d --name "$name-server" --network host -e FLOCKXR_ADDRESS=127.0.0.1 -e FLOCKXR_PORT="$port" \
  "${dds[@]}" "$tag" server > /dev/null
containers+=("$name-server")
for _ in $(seq 1 100); do curl -fsSk --max-time 2 "https://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break; sleep 0.2; done
echo "server container: /healthz answers $(since "$t") s after docker run"
wait_healthy "$name-server"
echo "server container: healthy $(since "$t") s after docker run"
[ "$(curl -fsSk --max-time 5 "https://127.0.0.1:$port/healthz")" = "ok" ] || fail "/healthz did not answer ok"
page="$(curl -fsSk --max-time 5 "https://127.0.0.1:$port/")" || fail "GET / over https failed"
grep -q '<script type="module"' <<< "$page" || fail "GET / is not the built web client: $page"
asset="$(grep -o 'src="[^"]*assets/[^"]*\.js"' <<< "$page" | head -1 | cut -d'"' -f2 | sed 's|^\.*/*|/|')"
[ -n "$asset" ] && curl -fsSk --max-time 5 -o /dev/null "https://127.0.0.1:$port$asset" || fail "the web client's script $asset is not served"

t=$(now)
docker run -d --name "$name-fleet" --network host "${dds[@]}" "$tag" dronesim > /dev/null
containers+=("$name-fleet")
wait_healthy "$name-fleet"
echo "fleet container: healthy $(since "$t") s after docker run"

# Every drone of the fleet's scenario (its link: dds entries) live on the server at https port
# $1: a spectator reads the TeamState frames; the last one must list each drone, none lost.
ids=$(docker run --rm --entrypoint sh "$tag" -c "grep -o '{id: [^,]*,.*link: dds' /etc/flockxr/scenarios/fleet.yaml | cut -d' ' -f2 | tr -d ,")
[ -n "$ids" ] || fail "no link: dds drone in the fleet's scenario"
expect_drones_live() {
  local live="" all=0 last_time id _
  for _ in $(seq 1 6); do
    "$client" --tls --port "$1" --role spectator --duration 3 --quiet --record-drones "$work/drones.csv" > "$work/client.log" 2>&1 \
      || fail "flockxr-client failed: $(cat "$work/client.log")"
    last_time=$(tail -1 "$work/drones.csv" | cut -d, -f2)
    live=$(awk -F, -v t="$last_time" 'NR > 1 && $2 == t && $8 == 0 { print $4 }' "$work/drones.csv" | sort | tr '\n' ' ')
    all=1
    for id in $ids; do grep -qw "$id" <<< "$live" || all=0; done
    [ $all -eq 1 ] && break
  done
  [ $all -eq 1 ] || fail "not every drone of the fleet is live on the server: live '$live', expected '$(echo $ids)'"
  echo "every drone of the fleet live on the server over DDS: $live"
}
expect_drones_live "$port"

# A clean stop: SIGTERM, each program exits 0 within docker stop's grace time.
for c in "$name-fleet" "$name-server"; do
  t=$(now)
  docker stop -t 10 "$c" > /dev/null
  code="$(docker inspect -f '{{.State.ExitCode}}' "$c")"
  [ "$code" = "0" ] || fail "$c exited $code on docker stop"
  echo "$c stopped cleanly in $(since "$t") s"
done
# Compose: the same image, the compose file as a user runs it (its own network, port published).
if docker compose version >/dev/null 2>&1; then
  compose=(docker compose)
else
  if ! command -v docker-compose >/dev/null; then
    apt-get update -qq >/dev/null || true
    apt_install docker-compose || fail "cannot install Debian's docker-compose"
  fi
  compose=(docker-compose)
fi
compose+=(-p "$project" -f "$src/deploy/compose.yaml")
echo "compose: $("${compose[@]}" version 2>/dev/null | head -1)"
cport=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
t=$(now)
FLOCKXR_IMAGE="$tag" FLOCKXR_HTTPS_PORT="$cport" "${compose[@]}" up -d --no-build > "$work/compose.log" 2>&1 \
  || { cat "$work/compose.log"; fail "compose up failed"; }
for _ in $(seq 1 120); do curl -fsSk --max-time 2 "https://127.0.0.1:$cport/healthz" >/dev/null 2>&1 && break; sleep 0.5; done
[ "$(curl -fsSk --max-time 5 "https://127.0.0.1:$cport/healthz")" = "ok" ] \
  || { "${compose[@]}" logs --tail 40 2>&1; fail "compose: /healthz on the published port $cport did not answer ok"; }
echo "compose: /healthz on the published port $(since "$t") s after up"
expect_drones_live "$cport"
echo "compose: every drone live $(since "$t") s after up"
t=$(now)
FLOCKXR_IMAGE="$tag" FLOCKXR_HTTPS_PORT="$cport" "${compose[@]}" stop --timeout 10 > "$work/compose.log" 2>&1 \
  || { cat "$work/compose.log"; fail "compose stop failed"; }
for c in $(docker ps -a -q --filter "label=com.docker.compose.project=$project"); do
  code="$(docker inspect -f '{{.State.ExitCode}} {{.Name}}' "$c")"
  [ "${code%% *}" = "0" ] || fail "compose: ${code#* } exited ${code%% *} on stop"
done
FLOCKXR_IMAGE="$tag" FLOCKXR_HTTPS_PORT="$cport" "${compose[@]}" down --timeout 5 > "$work/compose.log" 2>&1 \
  || { cat "$work/compose.log"; fail "compose down failed"; }
compose=()
echo "compose: stopped cleanly, project removed in $(since "$t") s"
echo "container: 1 passed, 0 failed"
