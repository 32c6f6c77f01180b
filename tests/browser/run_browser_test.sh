#!/bin/sh
# CTest entry for the replay-page browser test: skips (exit 77) only when node or Debian's
# chromium is missing; otherwise runs replay_test.mjs (needs `npm ci` in this folder).
# usage: run_browser_test.sh TILTLAB_BINARY WORK_DIR
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v node >/dev/null 2>&1; then echo "SKIP: node not found"; exit 77; fi
if [ ! -x "${TILT_CHROMIUM:-/usr/bin/chromium}" ]; then echo "SKIP: ${TILT_CHROMIUM:-/usr/bin/chromium} not found"; exit 77; fi
exec node "$here/replay_test.mjs" "$@"
