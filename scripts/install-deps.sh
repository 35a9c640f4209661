#!/usr/bin/env bash
# Installs FlockXR's Debian 12 build and test dependencies with apt-get; quiet and quick when
# everything is already installed. Needs root (or sudo).
set -euo pipefail

packages=(
  cmake g++ ccache pkg-config
  libeigen3-dev liboctomap-dev
  libyaml-cpp-dev libcli11-dev
  libflatbuffers-dev flatbuffers-compiler
  libcaf-dev libboost1.81-dev libssl-dev
  cyclonedds-dev cyclonedds-tools
  doctest-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "Installing: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
