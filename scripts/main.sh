#!/usr/bin/env bash
# The main job: set up and build, then lint and compile every chapter program under shaders/
# and run the numerical conformance check on llvmpipe and softpipe, writing the report to
# out/report/ (index.md, results.json, the images), outside the build tree: the check replaces
# its report folder whole, and build/report/ is CMake's folder of the report/ library.
# --quiet-timing: the report's timings are then each run's taken alone, not while the check's
# other draws and judgements share the cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
build/bin/shadecheck validate shaders
exec build/bin/shadecheck check shaders --backend all --report out/report --quiet-timing "$@"
