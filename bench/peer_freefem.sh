#!/usr/bin/env bash
# The engine's fluid step side by side with FreeFEM's (issue "The FSI step at the price of a fluid
# step" §5): the same semi-implicit Navier-Stokes step on the paper's half channel at matched
# vertex counts, FreeFEM with P1b/P1 and P2/P1 and its UMFPACK (a fresh factorisation every
# step), the engine with a fresh LU every step (interval 1) and with its default schedule
# (interval 10: GMRES on a stale LU in between). One process at a time, medians over the steps.
# Usage: bash bench/peer_freefem.sh [steps=20] [n ...=16 32 64]   (needs build/ and freefem++)
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-20}"
shift || true
levels=("$@")
[ ${#levels[@]} -gt 0 ] || levels=(16 32 64)
command -v FreeFem++ > /dev/null || { echo "peer_freefem: FreeFem++ not found (apt-get install freefem++)" >&2; exit 1; }
[ -x build/bench/fluid_step ] || { echo "peer_freefem: build/bench/fluid_step missing (run scripts/setup.sh)" >&2; exit 1; }
export OPENBLAS_NUM_THREADS=1
# The engine's mean step [ms] from its table row: "| 1/n | V | ... | median (mean M) | ...".
engine_step() {
  build/bench/fluid_step "$steps" "$1" "$2" | awk -F'|' '/^\| 1\// { match($9, /mean [0-9.]+/); print substr($9, RSTART + 5, RLENGTH - 5), $3 }'
}
ff_step() {
  (cd /tmp && FreeFem++ -nw "$OLDPWD/bench/freefem/ns_step.edp" -n "$1" -steps "$steps" -elem "$2" 2>&1) |
    awk '/^freefem/ { print $10, $6, $8, $12 }'
}
printf '| h | vertices | engine, LU every step [ms] | engine, default [ms] | FreeFEM P1b/P1 [ms] (unknowns) | FreeFEM P2/P1 [ms] (unknowns) | P1b/P1 ÷ engine default | FreeFEM max u [cm/s] |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for n in "${levels[@]}"; do
  read -r e1 v1 < <(engine_step 1 "$n")
  read -r e10 _ < <(engine_step 10 "$n")
  read -r f1 fv f1n umax1 < <(ff_step "$n" P1b)
  read -r f2 _ f2n _ < <(ff_step "$n" P2)
  printf '| 1/%s | %s / %s | %s | %s | %s (%s) | %s (%s) | %.1f | %s |\n' "$n" "$v1" "$fv" "$e1" "$e10" "$f1" "$f1n" \
    "$f2" "$f2n" "$(echo "$f1 / $e10" | bc -l)" "$umax1"
done
