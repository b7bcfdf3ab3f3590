#!/usr/bin/env bash
# The main job: set up and build, then lint and compile every chapter program under shaders/
# and run the numerical conformance check on llvmpipe and softpipe, writing the report to
# build/report/index.md. --quiet-timing: the report's timings are then each run's taken alone,
# not while the check's other draws and judgements share the cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
build/bin/shadecheck validate shaders
exec build/bin/shadecheck check shaders --backend all --report build/report --json build/report/results.json --quiet-timing "$@"
