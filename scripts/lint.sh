#!/usr/bin/env bash
# The checks npm test runs first (npm run lint): ESLint (eslint.config.mjs),
# Prettier's formatting of the JavaScript, CSS, HTML and JSON (.prettierrc.json,
# .prettierignore) and clang-format's of the C++ (.clang-format).
# With --fix (npm run format): rewrites the files into that formatting instead
# (ESLint still only checks: its findings are mistakes to fix by hand).
set -euo pipefail
cd "$(dirname "$0")/.."

fix=false
[[ ${1:-} == --fix ]] && fix=true

# The format checks are clang-format 14's (Debian 12's); another version
# formats some constructs differently.
clang_format=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z $clang_format ]]; then
  echo "lint: clang-format is missing; bash scripts/setup.sh installs it (Debian package clang-format)" >&2
  exit 1
fi

# The C++ the repository holds (tracked or new), without the generated headers.
mapfile -t cpp < <(git ls-files --cached --others --exclude-standard -- 'cpp/*' 'tests/native/*' 'bench/*' 'accuracy/*' |
  grep -E '\.(cpp|hpp|h)$' | grep -v '\.gen\.' | sort -u)

status=0
echo "== ESLint"
npx eslint --cache --cache-location build/lint/eslint-cache . || status=1
if $fix; then
  echo "== Prettier (writing)"
  npx prettier --cache --cache-location build/lint/prettier-cache --log-level warn --write .
  echo "== clang-format (writing, $("$clang_format" --version | grep -o 'version [0-9.]*'))"
  "$clang_format" -i "${cpp[@]}"
else
  echo "== Prettier (npm run format fixes what it lists)"
  npx prettier --cache --cache-location build/lint/prettier-cache --log-level warn --check . || status=1
  echo "== clang-format, ${#cpp[@]} files (the first difference in each; npm run format fixes them)"
  "$clang_format" --dry-run -Werror --ferror-limit=1 "${cpp[@]}" || status=1
fi
exit $status
