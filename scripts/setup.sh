#!/usr/bin/env bash
# Installs what RotLab needs on Debian 12 and is missing: the Debian packages
# (as root; otherwise prints the exact apt line) and the npm packages.
# Usage: scripts/setup.sh [browser] [package ...]
#   "browser" adds what the tests need beyond the build: Chromium for the page
#   tests, scipy and Eigen to run the "Copy as code" snippets (tests/js/codegen.test.js
#   and bvh.test.js; g++ and GLM are in the list already), and a Chinese font so
#   the zh pages render (and screenshot) as text, not boxes; other words are further Debian
#   packages (npm run bench and accuracy ask for theirs this way).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make libgtest-dev libglm-dev emscripten clang libclang-rt-14-dev clang-format)
for extra in "$@"; do
  if [[ $extra == browser ]]; then packages+=(chromium python3-scipy libeigen3-dev fonts-wqy-zenhei); else packages+=("$extra"); fi
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages. Install them with:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

# Node 20 or newer (package.json engines; playwright-core needs it too).
node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if ((node_major < 20)); then
  echo "setup: RotLab needs Node.js 20 or newer (found $(node --version 2>/dev/null || echo none))." >&2
  echo "  Install Node 20 (e.g. from nodejs.org or nodesource) and npm, then run this again." >&2
  exit 1
fi

# npm ci when node_modules is absent or older than the lock file.
if [[ ! -d node_modules || package-lock.json -nt node_modules/.package-lock.json ]]; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
fi
