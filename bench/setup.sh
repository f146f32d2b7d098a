#!/usr/bin/env bash
# Installs and builds what `npm run bench` and `npm run accuracy` need, on a
# fresh clone too: scripts/setup.sh with the extra Debian packages below
# (as root; otherwise it prints the apt line and stops) and npm ci,
# the wasm module, the native programs in build/bench and build/accuracy,
# and the streaming floor build/bench/floor.wasm.
# Usage: bench/setup.sh [bench|accuracy|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}

extra=(python3-matplotlib)
if [[ $what != bench ]]; then extra+=(libeigen3-dev python3-numpy python3-scipy python3-mpmath); fi
bash scripts/setup.sh "${extra[@]}"

bash scripts/build.sh wasm >/dev/null

# The core's sources and the flags the core is built with (CMakeLists.txt).
core=(cpp/rotlab/*.cpp cpp/api/*.cpp)
flags=(-std=c++17 -O3 -DNDEBUG -Icpp -fno-exceptions -fno-fast-math -ffp-contract=off -DGLM_FORCE_CTOR_INIT -DGLM_FORCE_EXPLICIT_CTOR)

# Builds $1 from the sources after it unless it is newer than all of them.
build() {
  local exe=$1
  shift
  local stale=0
  [[ -x $exe ]] || stale=1
  if ((!stale)); then
    for f in "$@" cpp/rotlab/*.hpp cpp/api/*.hpp; do
      [[ $f == -* || ! -f $f ]] && continue
      [[ $f -nt $exe ]] && stale=1 && break
    done
  fi
  if ((stale)); then
    mkdir -p "$(dirname "$exe")"
    echo "bench/setup: building $exe"
    g++ "${flags[@]}" "$@" -o "$exe"
  fi
}

if [[ $what != accuracy ]]; then
  build build/bench/native_bench bench/native_bench.cpp "${core[@]}"
  # The streaming floor (bench/floor.cpp): a standalone wasm module.
  if [[ ! -f build/bench/floor.wasm || bench/floor.cpp -nt build/bench/floor.wasm ]]; then
    echo "bench/setup: building build/bench/floor.wasm"
    NODE_PATH=/usr/share/nodejs emcc -O3 -msimd128 --no-entry -sSTANDALONE_WASM -sALLOW_MEMORY_GROWTH=1 bench/floor.cpp -o build/bench/floor.wasm
  fi
fi
if [[ $what != bench ]]; then
  build build/accuracy/peers_native accuracy/peers_native.cpp -I/usr/include/eigen3
fi
