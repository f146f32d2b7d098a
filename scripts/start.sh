#!/usr/bin/env bash
# npm start: installs what is missing, builds the module, and says where it is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh wasm
echo "RotLab's wasm module is built: $(pwd)/build/wasm/rotlab_core.{js,wasm}"
echo "Try it: node -e \"require('./').loadRotLab().then(rl => console.log(rl.analyze({euler: {seq: 'ZYX', angles: [1.2566, 0.7854, 1.0472]}})))\""
