#!/usr/bin/env bash
# Set up, build, and run every test (unit and end-to-end) with CTest; then build the CLI once
# more in an optimised build type with -Werror, so that a warning only -O3 raises fails here.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build -j2 --output-on-failure --timeout 300 "$@"
cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release -DSHADECHECK_WERROR=ON -DSHADECHECK_TESTS=OFF \
  -DSHADECHECK_BENCH=OFF >/dev/null
cmake --build build-release -j2 --target shadecheck
