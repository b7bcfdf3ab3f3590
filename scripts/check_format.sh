#!/usr/bin/env bash
# Fails, naming the files, when a tracked C++ file differs from what clang-format makes of it
# with the repository's .clang-format: the tree keeps one format, and a change keeps it too.
set -euo pipefail
cd "$(dirname "$0")/.."
FORMAT="${CLANG_FORMAT:-clang-format}"
unformatted=()
while IFS= read -r -d '' file; do
  if ! "$FORMAT" --dry-run --Werror "$file" >/dev/null 2>&1; then unformatted+=("$file"); fi
done < <(git ls-files -z '*.h' '*.cpp' '*.inc' '*.c')
if [ ${#unformatted[@]} -gt 0 ]; then
  echo "check_format: not formatted by $FORMAT (run: $FORMAT -i FILE):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
