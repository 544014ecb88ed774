#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted with the repository's .clang-format.
# Fix with: git ls-files '*.cc' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null 2>&1; then
  echo "check_format: clang-format is not installed (apt-get install clang-format)" >&2
  exit 1
fi
git ls-files -z '*.cc' '*.h' | xargs -0 clang-format --dry-run -Werror
echo "check_format: $(git ls-files '*.cc' '*.h' | wc -l) files formatted"
