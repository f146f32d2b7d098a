#!/usr/bin/env bash
# Builds an experimental variant of the wasm module without touching cpp/ or
# CMakeLists.txt: copies CMakeLists.txt, cmake/ and cpp/ to
# build/variants/NAME/src, lays the files of bench/variants/OVERLAY/ over them
# (same relative paths, e.g. cpp/api/batch.cpp; *.patch files in it are
# applied with patch -p1 instead; several overlays as A,B; "-" for none), and
# builds with extra compile and link flags into build/variants/NAME/wasm.
# Usage: bench/variants/build.sh NAME OVERLAY[,OVERLAY...]|- [CXXFLAGS] [LDFLAGS]
# Then: node bench/run.cjs --module build/variants/NAME/wasm --only rotlab
#       /usr/bin/python3 accuracy/report.py --module build/variants/NAME/wasm
set -euo pipefail
cd "$(dirname "$0")/../.."
name=$1 overlay=$2 cxx=${3:-} ld=${4:-}
dir=build/variants/$name
rm -rf "$dir/src"
mkdir -p "$dir/src"
cp -r CMakeLists.txt cpp "$dir/src/"
[[ -d cmake ]] && cp -r cmake "$dir/src/"
if [[ $overlay != - ]]; then
  IFS=, read -ra layers <<<"$overlay"
  for l in "${layers[@]}"; do
    # Files are copied over; *.patch files (diff -u, paths a/cpp/...) are applied.
    (cd "bench/variants/$l" && find . -type f ! -name '*.patch') | while read -r f; do
      mkdir -p "$dir/src/$(dirname "$f")" && cp "bench/variants/$l/$f" "$dir/src/$f"
    done
    for p in "bench/variants/$l"/*.patch; do [[ -e $p ]] && patch -s -p1 -d "$dir/src" <"$p"; done
  done
fi
export NODE_PATH=/usr/share/nodejs
emcmake cmake -S "$dir/src" -B "$dir/wasm" -DCMAKE_BUILD_TYPE=Release -DROTLAB_TESTS=OFF \
  -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node -DCMAKE_CXX_FLAGS="$cxx" -DCMAKE_EXE_LINKER_FLAGS="$ld" >/dev/null 2>&1
cmake --build "$dir/wasm" -j"$(nproc)" >/dev/null
ls -l "$dir/wasm/rotlab_core.wasm" | awk '{print $5, $9}'
