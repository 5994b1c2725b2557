#!/usr/bin/env bash
# Sets everything up and runs the test suite. Default: the `quick` label (what CI runs);
# `scripts/test.sh long` runs the long tests (convergence tables, whole-paper runs).
set -euo pipefail
cd "$(dirname "$0")/.."
label="${1:-quick}"
scripts/setup.sh
cd build
ctest -L "^${label}\$" -j "$(nproc)" --output-on-failure --timeout 1800
