#!/usr/bin/env bash
# Installs what FlockXR needs, builds it into build/ and runs the main job: for now the
# paper's experiment (baseline against shared control, in simulation) into out/experiment/.
# Extra arguments go to flockxr-experiment (e.g. --seeds 5, --scenario FILE).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" --target flockxr-experiment
out="$root/out/experiment"
"$root/build/clients/experiment/flockxr-experiment" --out "$out" "$@"
echo
cat "$out/table.md"
echo
echo "Plots: $out/trajectories.svg, obstacle_distance.svg, inter_agent_distance.svg (open them in a browser)"
