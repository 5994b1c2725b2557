#!/usr/bin/env bash
# Installs the Debian packages the project needs (as root, when missing), then configures and
# builds in build/ (Release). Idempotent: a second run only rebuilds what changed.
# Usage: scripts/setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config
          libeigen3-dev libsuitesparse-dev libopenblas0-pthread gmsh libgmsh-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev
          libopencv-dev libopencv-contrib-dev fonts-dejavu-core chromium
          freefem++ bc openmpi-bin libopenmpi-dev valgrind
          clang libclang-rt-dev)  # clang + libFuzzer: scripts/fuzz.sh, scripts/test_sanitize.sh
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing packages: ${missing[*]} (run as root, or install them with apt-get)" >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > /dev/null
cmake --build build -j "$(nproc)"
