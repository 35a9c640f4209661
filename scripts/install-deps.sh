#!/usr/bin/env bash
# Installs FlockXR's Debian 12 build and test dependencies: Debian packages with apt-get
# (Chromium for the browser tests among them, unless `--no-browser` or FLOCKXR_NO_BROWSER=1),
# a Node.js that vite supports (^20.19 or >=22.12: where the machine's is older, such as
# Debian 12's own Node 18, `npm install -g node@20` from the npm registry), then the web
# client's npm packages with `npm ci` from webxr/package-lock.json under that Node.
# Quiet and quick when everything is installed. Needs root (or sudo) for apt-get and npm -g.
# Behind a TLS-intercepting proxy, npm needs its CA: NODE_EXTRA_CA_CERTS=/path/to/ca.pem.
set -euo pipefail

no_browser="${FLOCKXR_NO_BROWSER:-0}"
for arg in "$@"; do
  case "$arg" in
    --no-browser) no_browser=1 ;;
    *) echo "install-deps.sh: unknown option '$arg' (--no-browser)" >&2; exit 2 ;;
  esac
done

packages=(
  cmake make g++ ccache pkg-config
  libeigen3-dev liboctomap-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev
  libflatbuffers-dev flatbuffers-compiler
  libcaf-dev libboost1.81-dev libssl-dev
  cyclonedds-dev cyclonedds-tools
  doctest-dev libbenchmark-dev
  libzstd-dev liblz4-dev zlib1g-dev
)
[ "$no_browser" = "1" ] || packages+=(chromium)
# npm (and with it a Node) from Debian only when the machine has none; its Node may be too old
# for vite, which the step below replaces.
command -v npm >/dev/null || packages+=(nodejs npm)

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# A Node that vite supports: ^20.19 or >=22.12.
node_supported() {
  command -v node >/dev/null && node -e '
    const [major, minor] = process.versions.node.split(".").map(Number);
    process.exit((major === 20 && minor >= 19) || (major === 22 && minor >= 12) || major > 22 ? 0 : 1);'
}
if ! node_supported; then
  echo "Node $(node --version 2>/dev/null || echo none) is too old for vite (^20.19 or >=22.12): npm install -g node@20"
  $sudo npm install -g --no-audit --no-fund --loglevel=error node@20 >/dev/null
  # npm's global bin (/usr/local/bin for Debian's npm) ahead of Debian's /usr/bin/node.
  PATH="$(npm prefix -g)/bin:$PATH"
  hash -r
  node_supported || { echo "install-deps.sh: node is still $(node --version) after npm install -g node@20 (is $(npm prefix -g)/bin ahead of /usr/bin in PATH?)" >&2; exit 1; }
fi

# The web client's packages, exactly as locked, under this Node (an npm ci under an older Node
# skips optional bindings vite needs, so the Node's major version is part of the stamp);
# skipped when node_modules matches.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/../webxr" && pwd)"
stamp="$web/node_modules/.package-lock.json.installed"
expected() { echo "node $(node -p 'process.versions.node.split(".")[0]')"; cat "$web/package-lock.json"; }
if ! expected | cmp -s - "$stamp" 2>/dev/null; then
  echo "npm ci in webxr/ (node $(node --version))"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  expected > "$stamp"
fi
