#!/usr/bin/env bash
# Builds RotLab. Usage: scripts/build.sh [native|wasm|site|fuzz|all] (default all).
#   native: the core and its GoogleTest suites (build/native)
#   wasm:   the WebAssembly module (build/wasm/rotlab_core.{js,wasm})
#   site:   the wasm module, then the playground bundled into build/site
#   fuzz:   the libFuzzer targets of the text parser and of parseRotation, with ASan and UBSan (build/fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
jobs=$(nproc)

native() {
  cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build/native -j"$jobs"
}

wasm() {
  # emcc at -O1 and above needs acorn from Debian's Node modules.
  export NODE_PATH=/usr/share/nodejs
  # The emulator emcmake picks for ctest does not run on Node 20; no wasm
  # tests run under ctest, but keep the configure clean.
  emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release -DROTLAB_TESTS=OFF \
    -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node >/dev/null
  cmake --build build/wasm -j"$jobs"
}

fuzz() {
  CXX=clang++ cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROTLAB_TESTS=OFF -DROTLAB_FUZZ=ON >/dev/null
  cmake --build build/fuzz -j"$jobs" --target parse_fuzzer rotation_text_fuzzer
}

case "$what" in
  native) native ;;
  wasm) wasm ;;
  site) wasm && node scripts/build-site.mjs ;;
  fuzz) fuzz ;;
  all) native && wasm && node scripts/build-site.mjs ;;
  *) echo "usage: $0 [native|wasm|site|fuzz|all]" >&2; exit 2 ;;
esac
