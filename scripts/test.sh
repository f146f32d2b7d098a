#!/usr/bin/env bash
# npm test: installs what is missing, builds, and runs every suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== native build and GoogleTest (ctest)"
bash scripts/build.sh native
ctest --test-dir build/native --output-on-failure -j"$(nproc)" | tail -n 5
echo "== wasm build"
bash scripts/build.sh wasm
ls -l build/wasm/rotlab_core.js build/wasm/rotlab_core.wasm
echo "== Jest (Node, against the wasm module)"
npx jest --ci
echo "== fuzzing the parser briefly"
bash scripts/fuzz.sh "${ROTLAB_FUZZ_SECONDS:-20}"
