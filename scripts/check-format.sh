#!/usr/bin/env bash
# Checks that every C++ source follows .clang-format (CI runs it; installs clang-format first).
# Fix what it reports with: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
SAND_FORMAT=1 scripts/setup.sh
files=$(git ls-files '*.cpp' '*.hpp' '*.h')
if ! clang-format --dry-run -Werror $files; then
  echo "check-format: the files above differ from .clang-format" >&2
  exit 1
fi
echo "check-format: $(echo "$files" | wc -w) files follow .clang-format"
