#!/usr/bin/env bash
# Sets everything up and runs the main job: for now the default fluid case (the paper's
# straight tube without a valve, one pulse period), writing results/default_fluid/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OPENBLAS_NUM_THREADS=1
build/study/study --output results/default_fluid "$@"
