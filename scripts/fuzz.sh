#!/usr/bin/env bash
# Fuzzes the text parser and parseRotation (libFuzzer + ASan + UBSan;
# cpp/fuzz/: parse_fuzzer, rotation_text_fuzzer), each from its committed
# inputs (tests/native/parse_*, tests/native/rotation_text_corpus).
#
# Usage: scripts/fuzz.sh [SECONDS]            what npm test runs (SECONDS 20)
#        scripts/fuzz.sh --explore SECONDS    a long run, to look for findings
#
# The first form cannot fail by luck: it replays the committed inputs
# (tests/native/parse_corpus, seeds, and tests/native/parse_regressions,
# findings), then fuzzes from them alone with a fixed seed for a fixed number
# of runs, SECONDS x ROTLAB_FUZZ_RATE (1000; about SECONDS of wall time on a
# loaded 2-core machine). The same source gives the same runs on every
# machine (-reload=0: by default libFuzzer re-reads its corpus folder every
# second, which made two runs of one seed differ); ROTLAB_FUZZ_SEED (1)
# picks another fixed sequence.
# --explore fuzzes for SECONDS of wall time from a random seed and keeps what
# it learns in build/fuzz/corpus. A finding is saved as build/fuzz/crash-*:
# fix it, then keep it as tests/native/parse_regressions/<what it found>.
set -euo pipefail
cd "$(dirname "$0")/.."
explore=0
if [[ "${1:-}" == "--explore" ]]; then
  explore=1
  shift
fi
seconds=${1:-60}
bash scripts/build.sh fuzz
# UBSan's checks are recoverable in this build: without halt_on_error it only
# prints, and the run passes (how a float-to-size_t cast went unnoticed).
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
common=(-max_len=1024 -timeout=5 -rss_limit_mb=2048 -dict=cpp/fuzz/parse.dict
  -artifact_prefix=build/fuzz/ -print_final_stats=1)

# Output goes to a log and its tail to the terminal; the fuzzer's exit
# status is the script's (a finding, a crash, a leak or a timeout fails).
run() {
  local log=build/fuzz/last.log status=0
  "$fuzzer" "${common[@]}" "$@" >"$log" 2>&1 || status=$?
  grep -E "^Done|DONE|ERROR|broken|SUMMARY" "$log" || true
  if ((status != 0)); then
    tail -n 40 "$log"
    echo "fuzz: failed (status $status); the input is build/fuzz/crash-* (see $log)" >&2
  fi
  return "$status"
}

# One fuzzer: its name, then its folders of committed inputs.
fuzz_one() {
  fuzzer=build/fuzz/$1
  shift
  local dirs=("$@") inputs=()
  for d in "${dirs[@]}"; do inputs+=("$d"/*); done
  echo "== $(basename "$fuzzer"): replaying the ${#inputs[@]} committed inputs"
  run "${inputs[@]}"
  if ((explore)); then
    mkdir -p "build/fuzz/corpus-$(basename "$fuzzer")"
    run -max_total_time="$seconds" "build/fuzz/corpus-$(basename "$fuzzer")" "${dirs[@]}"
  else
    local runs=$((seconds * ${ROTLAB_FUZZ_RATE:-1000})) work="build/fuzz/run-$(basename "$fuzzer")"
    rm -rf "$work" && mkdir -p "$work"
    echo "fuzzing: seed ${ROTLAB_FUZZ_SEED:-1}, $runs runs"
    run -seed="${ROTLAB_FUZZ_SEED:-1}" -runs="$runs" -reload=0 "$work" "${dirs[@]}"
  fi
}

fuzz_one parse_fuzzer tests/native/parse_corpus tests/native/parse_regressions
fuzz_one rotation_text_fuzzer tests/native/rotation_text_corpus
