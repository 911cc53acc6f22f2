#!/usr/bin/env bash
# Fails when a tracked C++ file is not clang-formatted (.clang-format at the root).
# `make format` fixes them.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc')
if ! clang-format --dry-run --Werror "${files[@]}" 2> /tmp/testbed-format.log; then
  grep -E "^[^ ].*: (error|warning):" /tmp/testbed-format.log | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'
  echo "run 'make format' to fix" >&2
  exit 1
fi
echo "format: ${#files[@]} files ok"
