#!/usr/bin/env bash
# Sets everything up and runs the main job: for now one case of the paper's Test 1 (straight
# tube, rigid leaflet, θ_block = 45°, one pulse period), writing results/paper_test1/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OPENBLAS_NUM_THREADS=1
build/study/study --output results/paper_test1 "$@"
