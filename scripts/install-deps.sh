#!/usr/bin/env bash
# Installs the Debian packages tiltlab needs, only those that are missing.
# Runs as root on Debian 12 (uses sudo when not root and sudo exists).
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config git
  libcgal-dev libboost-graph-dev libz3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libcairo2-dev libpng-dev
  python3 python3-jsonschema
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  libopenmpi-dev openmpi-bin
)
# Extras for the browser test of the replay page (scripts/test.sh passes --browser).
if [[ "${1:-}" == "--browser" ]]; then
  packages+=(chromium)
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 && SUDO="sudo" || { echo "install-deps: run as root to install: ${missing[*]}" >&2; exit 1; }
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
