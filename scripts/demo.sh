#!/usr/bin/env bash
# First command of README.md: installs what is missing, builds, and runs the main job on
# the bundled default world — can it be collected, and the shortest collecting plan
# (found by the exact solver, replayed by the independent validator).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
world=instances/default.tilt
run() {
  echo
  echo "== tiltlab $*"
  set +e
  ./build/tiltlab "$@"
  local rc=$?
  set -e
  return $rc
}
run info "$world"
run analyze "$world" || [[ $? == 10 ]]  # exit 10 = collectable
run collect "$world" --plan-out build/default.plan
mkdir -p build/demo
./build/tiltlab render "$world" --plan-file build/default.plan --frames every:4 -o build/demo/default_plan.png
./build/tiltlab replay "$world" --plan-file build/default.plan -o build/demo/default_replay.html
echo
echo "Pictures: build/demo/default_plan.png (frames) and build/demo/default_replay.html (open in a browser)."
