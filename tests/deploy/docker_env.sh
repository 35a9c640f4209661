#!/usr/bin/env bash
# Docker for the container test (sourced, or run as `docker_env.sh base-image` to make the base
# image alone). Where no daemon answers, installs Debian's docker.io (and debootstrap) and
# starts dockerd for the run the way it runs on our machines (vfs, no bridge: everything on
# --network host); stop_docker stops only a daemon started here, by its PID. Where the image
# debian:12 is missing and no registry is reachable, makes it from Debian's own packages
# (debootstrap --variant=minbase: a bare Debian 12) and keeps it for the next runs.
# Needs root (apt-get, dockerd, debootstrap).

docker_started_pid=""
docker_run_dir="${FLOCKXR_DOCKER_RUN_DIR:-/var/tmp/flockxr-docker}"

apt_install() {
  local i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null && return 0
    echo "docker_env: apt-get install $* failed (dpkg lock busy?), retry $i" >&2
    sleep 15
  done
  return 1
}

# Makes `docker` answer: the machine's daemon if it runs, else dockerd started here.
ensure_docker() {
  if docker info >/dev/null 2>&1; then return 0; fi
  if ! command -v dockerd >/dev/null; then
    echo "docker_env: installing Debian's docker.io"
    apt-get update -qq >/dev/null || true
    apt_install docker.io || { echo "docker_env: cannot install docker.io" >&2; return 1; }
  fi
  mkdir -p "$docker_run_dir"
  dockerd --storage-driver=vfs --iptables=false --ip6tables=false --bridge=none \
          --pidfile "$docker_run_dir/dockerd.pid" > "$docker_run_dir/dockerd.log" 2>&1 &
  docker_started_pid=$!
  local _
  for _ in $(seq 1 60); do
    docker info >/dev/null 2>&1 && { echo "docker_env: started dockerd (pid $docker_started_pid)"; return 0; }
    kill -0 "$docker_started_pid" 2>/dev/null || break
    sleep 1
  done
  echo "docker_env: dockerd did not start:" >&2
  tail -20 "$docker_run_dir/dockerd.log" >&2
  return 1
}

# Stops the daemon that ensure_docker started (none otherwise), by its PID.
stop_docker() {
  [ -n "$docker_started_pid" ] || return 0
  kill -TERM "$docker_started_pid" 2>/dev/null || true
  local _
  for _ in $(seq 1 30); do
    kill -0 "$docker_started_pid" 2>/dev/null || break
    sleep 1
  done
  kill -KILL "$docker_started_pid" 2>/dev/null || true
  wait "$docker_started_pid" 2>/dev/null || true
  docker_started_pid=""
}

# Makes sure debian:12 and debian:12-slim exist: the registry's when it can be reached (a
# `docker pull` is tried only when FLOCKXR_DOCKER_PULL=1), else a minbase debootstrap of
# bookworm, imported once and kept in the daemon for the next runs.
ensure_base_image() {
  if docker image inspect debian:12 >/dev/null 2>&1; then
    docker image inspect debian:12-slim >/dev/null 2>&1 || docker tag debian:12 debian:12-slim
    return 0
  fi
  if [ "${FLOCKXR_DOCKER_PULL:-0}" = "1" ] && docker pull -q debian:12 >/dev/null 2>&1 \
     && docker pull -q debian:12-slim >/dev/null 2>&1; then
    return 0
  fi
  command -v debootstrap >/dev/null || apt_install debootstrap \
    || { echo "docker_env: cannot install debootstrap" >&2; return 1; }
  local mirror="${FLOCKXR_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
  local root
  root="$(mktemp -d /var/tmp/flockxr-bookworm.XXXXXX)"
  echo "docker_env: making debian:12 with debootstrap --variant=minbase bookworm ($mirror)"
  if ! debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.log" 2>&1; then
    echo "docker_env: debootstrap failed:" >&2; tail -20 "$root.log" >&2
    rm -rf "$root" "$root.log"; return 1
  fi
  rm -f "$root"/var/cache/apt/archives/*.deb
  # The suites of Docker's own debian:12: the release, its updates and its security updates.
  rm -f "$root/etc/apt/sources.list"
  cat > "$root/etc/apt/sources.list.d/debian.sources" <<SOURCES
Types: deb
URIs: $mirror
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: ${FLOCKXR_DEBIAN_SECURITY_MIRROR:-http://deb.debian.org/debian-security}
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
  find "$root/var/lib/apt/lists" -maxdepth 1 -type f -delete   # keep partial/, owned by _apt
  chmod 755 "$root"   # mktemp's 0700 would become the image's /, closed to every other user
  tar -C "$root" -c . | docker import \
    --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    --change 'CMD ["bash"]' - debian:12 >/dev/null
  local rc=$?
  rm -rf "$root" "$root.log"
  [ $rc -eq 0 ] || { echo "docker_env: docker import failed" >&2; return 1; }
  docker tag debian:12 debian:12-slim
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  set -euo pipefail
  case "${1:-}" in
    base-image) ensure_docker; trap stop_docker EXIT; ensure_base_image ;;
    *) echo "usage: $0 base-image" >&2; exit 2 ;;
  esac
fi
