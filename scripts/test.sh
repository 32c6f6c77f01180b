#!/usr/bin/env bash
# Second command of README.md: installs what is missing, builds, and runs the whole
# default test suite (CTest; long sweeps carry the label `long` and are left out).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --browser
# playwright-core (npm) drives Debian's chromium in the replay-page browser test.
if command -v npm >/dev/null 2>&1 && [[ ! -d tests/browser/node_modules/playwright-core ]]; then
  (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
fi
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" -LE long "$@"
