#!/usr/bin/env bash
# Set up and build; build the CLI once more in an optimised build type with -Werror, so that a
# warning only -O3 raises fails here; then run every test (unit and end-to-end) with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release -DSHADECHECK_WERROR=ON -DSHADECHECK_TESTS=OFF \
  -DSHADECHECK_BENCH=OFF >/dev/null
cmake --build build-release -j2 --target shadecheck >/dev/null
ctest --test-dir build -j2 --output-on-failure --timeout 300 "$@"
