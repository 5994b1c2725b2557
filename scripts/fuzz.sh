#!/usr/bin/env bash
# Fuzzes the protocol reader (fuzz/protocol_fuzz.cpp) with libFuzzer under ASan + UBSan for a
# given time (default 60 s), seeded with protocols/*.json and the schema's keys as a dictionary.
# Builds in build-asan/ (clang, shared with scripts/test_sanitize.sh). New inputs go to
# build-asan/fuzz_corpus/, findings to build-asan/fuzz_findings/; exit status non-zero on a finding.
# Usage: scripts/fuzz.sh [seconds] [extra libFuzzer flags, e.g. -runs=100000]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
bash scripts/configure_asan.sh
cmake --build build-asan -j "$(nproc)" --target protocol_fuzz fuzz_dictionary
build-asan/fuzz/fuzz_dictionary > build-asan/protocol.dict
mkdir -p build-asan/fuzz_corpus build-asan/fuzz_findings
# -rss_limit_mb: bounded memory is part of the reader's contract (a protocol of at most 1 MiB);
# -timeout: one input taking 10 s is a hang; -max_len: past the largest seed, up to 64 KiB.
build-asan/fuzz/protocol_fuzz build-asan/fuzz_corpus protocols \
  -dict=build-asan/protocol.dict -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix=build-asan/fuzz_findings/ "$@"
