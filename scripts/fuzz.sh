#!/usr/bin/env bash
# Fuzzes the text parser (libFuzzer + ASan + UBSan).
# Usage: scripts/fuzz.sh [seconds]   (default 60; npm test runs it for 20)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/build.sh fuzz
mkdir -p build/fuzz/corpus
build/fuzz/parse_fuzzer build/fuzz/corpus tests/native/parse_corpus \
  -max_total_time="$seconds" -max_len=4096 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 2>&1 |
  tail -n 25
