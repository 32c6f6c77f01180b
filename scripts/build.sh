#!/usr/bin/env bash
# Configures and builds tiltlab (Release) into build/ (override with BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
# The Python package (built for /usr/bin/python3 unless -DPython_EXECUTABLE=... was given):
# copy it into that interpreter's site folder for local packages so that `import tiltlab`
# works from any folder (docs/python.md); skipped, with a note, when the folder is not writable.
if grep -q '^TILT_PYTHON:BOOL=ON' "$BUILD_DIR/CMakeCache.txt"; then
  site=$(sed -n 's/^TILT_PYTHON_INSTALL_DIR:PATH=//p' "$BUILD_DIR/CMakeCache.txt")
  if mkdir -p "$site" 2>/dev/null && [[ -w $site ]]; then
    cmake --install "$BUILD_DIR" --component python >/dev/null
  else
    echo "build: not installing the Python package into $site (not writable); use PYTHONPATH=$BUILD_DIR/python"
  fi
fi
