#!/usr/bin/env bash
# Sets everything up and runs the test suite. Default: the `quick` label (what CI runs), then
# the ranking guards: the coarse studies protocols/ci_quick.json (pressure-driven) and
# protocols/ci_sweep.json (flow-driven, two aorta sizes) must rank the stenosis grades the way
# their checks say (exit code 3 names every broken ranking). `scripts/test.sh long` runs the
# long tests (convergence tables, whole-paper runs) instead.
set -euo pipefail
cd "$(dirname "$0")/.."
label="${1:-quick}"
scripts/setup.sh
# The long label holds whole-paper runs (each Test 1 case over t in [0, 4] runs for tens of
# minutes on this 2-core machine): allow them 2 hours each.
timeout=$([ "$label" = long ] && echo 7200 || echo 1800)
(cd build && ctest -L "^${label}\$" -j "$(nproc)" --output-on-failure --timeout "$timeout")
if [ "$label" = quick ]; then
  # A fresh folder: the guard must be computed by this build, not skipped from an older run.
  rm -rf build/ci_quick build/ci_sweep
  OPENBLAS_NUM_THREADS=1 build/study/study protocols/ci_quick.json --output build/ci_quick
  # The sweep guard: three grades ranked within each of two aorta sizes at equal (prescribed) flow.
  OPENBLAS_NUM_THREADS=1 build/study/study protocols/ci_sweep.json --output build/ci_sweep
fi
