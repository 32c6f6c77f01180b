#!/usr/bin/env bash
# First command of README.md: installs what is missing, builds, and runs the main job —
# collecting the swarm of the bundled default world with a verified plan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
world=instances/default.tilt
echo
echo "== tiltlab info $world"
./build/tiltlab info "$world"
echo
echo "== tiltlab simulate $world --moves luld"
./build/tiltlab simulate "$world" --moves luld
