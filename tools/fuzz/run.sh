#!/usr/bin/env bash
# Fuzzes the case reader with libFuzzer for a bounded time (default 600 s) from a corpus of the
# cases and the bad cases; a finding is kept as build/fuzz/findings/crash-* and the run fails.
# Needs clang and libomp-dev (apt-get install clang libomp-dev).
#   tools/fuzz/run.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-600}
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
corpus=build/fuzz/corpus
mkdir -p "$corpus" build/fuzz/findings
cp cases/*.toml tests/app/*.toml tests/app/bad_cases/*.toml "$corpus"/
# an input that takes over 10 s or 2 GB is a finding too
ASAN_OPTIONS=detect_leaks=0 build/fuzz/tools/fuzz/fuzz_case_reader \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -artifact_prefix=build/fuzz/findings/ -print_final_stats=1 "$corpus"
