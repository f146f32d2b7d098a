#!/usr/bin/env bash
# npm test: installs what is missing, builds, and runs every suite.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== generated wire files up to date (wire/ -> scripts/gen-wire.mjs)"
node scripts/gen-wire.mjs --check
bash scripts/setup.sh browser
echo "== lint and format (ESLint, Prettier, clang-format; npm run format fixes the formatting)"
bash scripts/lint.sh
echo "== native build and GoogleTest (ctest)"
bash scripts/build.sh native
ctest --test-dir build/native --output-on-failure -j"$(nproc)"
echo "== wasm build and the playground site"
bash scripts/build.sh site
ls -l build/wasm/rotlab_core.js build/wasm/rotlab_core.wasm
echo "== Jest (Node, against the wasm module)"
npx jest --ci
echo "== browser tests (headless Chromium; screenshots in build/screenshots)"
npx jest --ci -c tests/e2e/jest.config.cjs
echo "== fuzzing the parser briefly"
bash scripts/fuzz.sh "${ROTLAB_FUZZ_SECONDS:-20}"
