#!/usr/bin/env bash
# npm start: installs what is missing, builds the module and the page, and
# serves the playground on http://127.0.0.1:${PORT:-8080}/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh site
exec node scripts/serve.cjs build/site
