#!/usr/bin/env bash
# Sets everything up and runs the test suite. Default: the `quick` label (what CI runs);
# `scripts/test.sh long` runs the long tests (convergence tables, whole-paper runs).
set -euo pipefail
cd "$(dirname "$0")/.."
label="${1:-quick}"
scripts/setup.sh
cd build
# The long label holds whole-paper runs (each Test 1 case over t in [0, 4] runs for tens of
# minutes on this 2-core machine): allow them 2 hours each.
timeout=$([ "$label" = long ] && echo 7200 || echo 1800)
ctest -L "^${label}\$" -j "$(nproc)" --output-on-failure --timeout "$timeout"
