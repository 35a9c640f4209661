#!/usr/bin/env bash
# Installs FlockXR's Debian 12 build and test dependencies: Debian packages with apt-get
# (Chromium for the browser tests, clang and its sanitizer runtimes for the fuzzers among
# them), then the web client's npm packages with `npm ci` from webxr/package-lock.json.
# Quiet and quick when everything is installed.
# Needs root (or sudo) for apt-get.
set -euo pipefail

packages=(
  cmake g++ ccache pkg-config
  libeigen3-dev liboctomap-dev
  libyaml-cpp-dev libcli11-dev
  libflatbuffers-dev flatbuffers-compiler
  libcaf-dev libboost1.81-dev libssl-dev
  cyclonedds-dev cyclonedds-tools
  doctest-dev libbenchmark-dev
  clang libclang-rt-14-dev
  chromium
)
# Node.js 20 and npm come with the machine; Debian's own (Node 18) only when there is none.
command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The web client's packages, exactly as locked; skipped when node_modules matches the lock.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/../webxr" && pwd)"
if ! cmp -s "$web/package-lock.json" "$web/node_modules/.package-lock.json.installed" 2>/dev/null; then
  echo "npm ci in webxr/"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$web/package-lock.json" "$web/node_modules/.package-lock.json.installed"
fi
