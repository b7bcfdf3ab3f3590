#!/usr/bin/env bash
# Set up and build; require the repository's C++ format; build the CLI once more in an optimised
# build type with -Werror, so that a warning only -O3 raises fails here; compare the chapter's
# figures by both paths; then run every test (unit and end-to-end) with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/check_format.sh
cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release -DSHADECHECK_WERROR=ON -DSHADECHECK_TESTS=OFF \
  -DSHADECHECK_BENCH=OFF >/dev/null
cmake --build build-release -j2 --target shadecheck >/dev/null
# The chapter judged by the fast path and by the plain one alone (check --plain): the same JSON
# apart from the timings, so the fast path cannot drift from the code that states the figures.
figures=$(mktemp -d)
trap 'rm -rf "$figures"' EXIT
build/bin/shadecheck check shaders --backend all --json "$figures/fast.json" >/dev/null
build/bin/shadecheck check shaders --backend all --plain --json "$figures/plain.json" >/dev/null
python3 scripts/same_figures.py "$figures/fast.json" "$figures/plain.json"
ctest --test-dir build -j2 --output-on-failure --timeout 300 "$@"
