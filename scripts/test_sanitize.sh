#!/usr/bin/env bash
# The unit tests, the contract tests and the study contract test built with AddressSanitizer +
# UndefinedBehaviorSanitizer (clang, -O1, build-asan/) and run; any sanitizer report fails the
# test that triggers it (-fno-sanitize-recover, ASan aborts). Left out: the report browser test
# (it drives Chromium, a separate program that is not instrumented), the body-fitted reference
# tests (test_bodyfitted, test_reference_hook: Gmsh is not instrumented) and the verification tests
# (valve dynamics, convergence: minutes each at ASan speed), which scripts/test.sh runs unsanitized.
# Time on the 2-core CI machine: docs/robustness.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure_asan.sh
targets=()
for f in tests/unit/*/test_*.cpp; do
  name="$(basename "$f" .cpp)"
  [ "$name" = test_report_browser ] && continue
  # Long tests (convergence ladders, hours at ASan speed) belong in tests/verification; skip one
  # placed here by mistake rather than stall CI.
  case "$name" in *_long) continue ;; esac
  # The body-fitted reference: Gmsh's library is not instrumented, and its P2/P1 solves take
  # minutes at ASan speed; scripts/test.sh runs both unsanitized.
  [ "$name" = test_bodyfitted ] && continue
  [ "$name" = test_reference_hook ] && continue
  targets+=("$name")
done
targets+=(test_study_contract)
cmake --build build-asan -j "$(nproc)" --target study "${targets[@]}"
# Each executable is one GoogleTest binary, run from its build folder as ctest would, as many
# at once as there are cores; a failing one's log tail is printed.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export OPENBLAS_NUM_THREADS=1
rm -f build-asan/*.failed
printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} sh -c \
  'cd build-asan/tests && ./{} --gtest_brief=1 > ../{}.log 2>&1 || { touch ../{}.failed; tail -40 ../{}.log; }'
failed=$(cd build-asan && for f in *.failed; do [ -e "$f" ] && printf '%s ' "${f%.failed}"; done; true)
echo "sanitized tests: ${#targets[@]} executables, failed: ${failed:-none}"
[ -z "$failed" ]
