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
# Exit code 3 means the study ran and some index does not rank the grades like the true energy
# loss: that is a finding of the study (the report shows which), not a failure of this job.
status=0
build/study/study protocols/stenosis_grades.json "$@" || status=$?
if [ "$status" -eq 3 ]; then
  echo "run_default: the study completed; some rankings are broken (a finding, see the report)"
  exit 0
fi
exit "$status"
