#!/usr/bin/env bash
# Configures build-asan/: clang with AddressSanitizer + UndefinedBehaviorSanitizer (AVS_SANITIZE),
# the fuzz target (AVS_FUZZ), -O1 (the sanitizers' usual level: a usable speed, exact reports),
# no benchmarks. Shared by scripts/test_sanitize.sh and scripts/fuzz.sh. Installs clang and
# libFuzzer (libclang-rt-dev) when missing, as root.
set -euo pipefail
cd "$(dirname "$0")/.."
for p in clang libclang-rt-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    [ "$(id -u)" -eq 0 ] || { echo "configure_asan: $p is missing (install it as root)" >&2; exit 1; }
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq --no-install-recommends clang libclang-rt-dev > /dev/null
  fi
done
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DAVS_SANITIZE=ON -DAVS_FUZZ=ON -DAVS_BUILD_BENCH=OFF > /dev/null
