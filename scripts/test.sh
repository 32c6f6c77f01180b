#!/usr/bin/env bash
# Second command of README.md: installs what is missing, builds, and runs the whole
# default test suite (CTest; long sweeps carry the label `long` and are left out).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --browser
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" -LE long "$@"
