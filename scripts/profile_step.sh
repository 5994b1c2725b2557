#!/usr/bin/env bash
# Callgrind profile of a stretch of FSI steps (bench/profile_step.cpp): instruction counts are
# repeatable where wall times are not. Prints the functions by inclusive cost and leaves the full
# profile in OUT (open it with kcachegrind or callgrind_annotate).
# Usage: scripts/profile_step.sh [OUT=/tmp/profile_step.out] [profile_step arguments...]
#   e.g. scripts/profile_step.sh /tmp/mono.out 32 monolithic implicit 41 10
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/profile_step.out}
shift || true
command -v valgrind > /dev/null || { echo "profile_step: valgrind is missing (scripts/setup.sh installs it)" >&2; exit 1; }
[ -x build/bench/profile_step ] || { echo "profile_step: build/bench/profile_step is missing (run scripts/setup.sh)" >&2; exit 1; }
export OPENBLAS_NUM_THREADS=1
valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out" build/bench/profile_step "$@"
callgrind_annotate --inclusive=yes "$out" | head -60
