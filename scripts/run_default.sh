#!/usr/bin/env bash
# Sets everything up and runs the main job: the default study, protocols/stenosis_grades.json
# (the paper's Test 1 at θ_block = 10°, 20°, 45° over t in [0, 4], and the sinus geometry of
# Test 2 at 45°), writing results/stenosis_grades/ with its HTML report
# results/stenosis_grades/report/index.html. A rerun skips finished cases and resumes
# interrupted ones. Extra arguments go to `study` (e.g. --jobs 1, --output DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OPENBLAS_NUM_THREADS=1
build/study/study protocols/stenosis_grades.json "$@"
