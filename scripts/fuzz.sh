#!/usr/bin/env bash
# The libFuzzer targets (docs/fuzzing.md), built with clang-14 under ASan and UBSan in build-fuzz.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]   replay fuzz/regressions, then fuzz each target (lint,
#                                           compile, port, scene, mesh, sources, texture; all by
#                                           default) for SECONDS
#                                           (60 by default; CI may use `scripts/fuzz.sh 10`)
#   scripts/fuzz.sh --regressions [TARGET...]  only replay fuzz/regressions
#   scripts/fuzz.sh --seed                  rebuild fuzz/corpus/ from shaders/ and tests/
#
# A target's run stops at its first fault (a crash, a sanitizer report, a leak, an input that
# takes over 25 s or 2.5 GiB); with FUZZ_FORK=1 it runs in libFuzzer's fork mode instead and
# goes on past faults for the whole time. Either way every faulting input is kept in
# build-fuzz/artifacts/TARGET/, replayed at the end and shown with the frames where it faulted,
# and the script exits 1. New corpus entries go to build-fuzz/corpus/TARGET/; fuzz/corpus/
# (committed) is only read.
#
# Environment: JOBS (build parallelism, 2), FUZZ_BUILD_DIR (build-fuzz), CC / CXX (clang-14),
# FUZZ_FORK (0).
set -uo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-2}
# Leaks inside Debian's Assimp, which shadecheck cannot free (fuzz/lsan.supp), are not faults.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp}
all_targets=(lint compile port scene mesh sources texture)

seed() {
  local shader_dirs=(fuzz/corpus/lint fuzz/corpus/compile fuzz/corpus/port)
  for dir in "${shader_dirs[@]}" fuzz/corpus/scene; do
    mkdir -p "$dir"
    find "$dir" -maxdepth 1 -type f ! -name 'extra-*' -delete  # extra-*: written by hand, kept
  done
  # Every shader in the repository's examples and test cases; names keep the folder.
  while IFS= read -r file; do
    name=$(echo "${file#tests/}" | tr '/' '-')
    name=${name#shaders-}
    for dir in "${shader_dirs[@]}"; do cp "$file" "$dir/$name"; done
  done < <(find shaders tests/lint_cases tests/check_cases -type f \( -name '*.vert' -o -name '*.frag' \) | sort)
  # Every scene, with its shader paths cut to the file name: fuzz_scene makes empty files of
  # those names beside the scene it reads, so that the reader gets past its path checks.
  while IFS= read -r file; do
    name=$(echo "${file#tests/}" | tr '/' '-')
    name=${name#shaders-}
    sed -E 's#^(vertex|fragment)( *= *)"([^"]*/)?([^"/]*)"#\1\2"\4"#' "$file" > "fuzz/corpus/scene/$name"
  done < <(find shaders tests/check_cases -type f -name '*.scene.toml' | sort)
  # The example meshes, and the small ones of the mesh tests, for fuzz_mesh.
  mkdir -p fuzz/corpus/mesh
  find fuzz/corpus/mesh -maxdepth 1 -type f ! -name 'extra-*' -delete
  cp shaders/examples/figure.obj fuzz/corpus/mesh/
  # The example textures, and small PNGs of each colour type and bit depth libpng converts.
  mkdir -p fuzz/corpus/texture
  find fuzz/corpus/texture -maxdepth 1 -type f ! -name 'extra-*' -delete
  cp shaders/examples/*.png fuzz/corpus/texture/
  python3 scripts/make_fuzz_pngs.py fuzz/corpus/texture
  for dir in "${shader_dirs[@]}" fuzz/corpus/scene fuzz/corpus/mesh fuzz/corpus/texture; do
    echo "$dir: $(find "$dir" -type f | wc -l) files, $(du -sb "$dir" | cut -f1) bytes"
  done
}

# What the fuzz build needs: the libraries every build links (scripts/setup.sh's PACKAGES list,
# read from that file so the two cannot drift apart) and the fuzz build's own clang-14 and
# libclang-rt-14-dev (libFuzzer, the sanitizer runtimes). clang is installed here, not by
# scripts/setup.sh: the default build and CI need no clang.
install_fuzz_packages() {
  local PACKAGES=() missing=()
  eval "$(sed -n '/^PACKAGES=(/,/^)/p' scripts/setup.sh)"
  for p in "${PACKAGES[@]}" clang-14 libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  echo "fuzz.sh: installing ${missing[*]}" >&2
  local sudo=""
  [[ $(id -u) -ne 0 ]] && sudo=sudo
  $sudo apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    { echo "fuzz.sh: could not install ${missing[*]}" >&2; exit 2; }
}

build_fuzzers() {
  install_fuzz_packages
  if [[ ! -f $build/CMakeCache.txt ]]; then
    CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSHADECHECK_FUZZ=ON -DSHADECHECK_TESTS=OFF -DSHADECHECK_BENCH=OFF > "$build.configure.log" 2>&1 ||
      { cat "$build.configure.log"; echo "fuzz.sh: configure failed" >&2; exit 2; }
  fi
  local names=()
  for t in "$@"; do names+=("fuzz_$t"); done
  cmake --build "$build" -j"$jobs" --target "${names[@]}" || { echo "fuzz.sh: build failed" >&2; exit 2; }
}

# The frames of a faulting input's report that say where it faulted: the first ones that are not
# the sanitizer's, libFuzzer's or the C library's.
where_it_faulted() {
  grep -E '^ +#[0-9]+ ' | grep -vE ' in (__sanitizer|__asan|__ubsan|fuzzer::|__interceptor|raise|abort|__libc|_start|std::terminate|__cxa|__gnu_cxx::__verbose)' |
    grep -vE '(libc\.so|libstdc\+\+\.so|compiler-rt|/sanitizer_common/|libFuzzer|fuzzer::)' | head -4 | sed -E 's/\(BuildId: [0-9a-f]+\)//; s/^ +/    /'
}

replay() {  # replay TARGET FILE...: 0 when none of them faults
  local target=$1; shift
  local bin=$build/bin/fuzz_$target failed=0
  for file in "$@"; do
    if "$bin" -runs=1 "$file" > "$build/replay.log" 2>&1; then
      echo "  ok     $file"
    else
      echo "  FAULT  $file"
      grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|SUMMARY' "$build/replay.log" | sed 's/^/    /'
      where_it_faulted < "$build/replay.log"
      failed=1
    fi
  done
  return $failed
}

regressions() {  # the inputs of fixed faults must pass; fuzz/regressions/glslang/ holds glslang's own
  local status=0
  for t in "$@"; do
    local files=()
    [[ -d fuzz/regressions/$t ]] && mapfile -t files < <(find "fuzz/regressions/$t" -maxdepth 1 -type f ! -name '*.md' | sort)
    [[ ${#files[@]} -eq 0 ]] && continue
    echo "== regressions: $t (${#files[@]})"
    replay "$t" "${files[@]}" || status=1
  done
  return $status
}

fuzz_one() {  # fuzz_one TARGET SECONDS
  local t=$1 seconds=$2
  local bin=$build/bin/fuzz_$t work=$build/corpus/$t artifacts=$build/artifacts/$t
  local dict=fuzz/dict/glsl.dict log=$build/fuzz-$t.log
  [[ $t == scene ]] && dict=fuzz/dict/toml.dict
  [[ $t == mesh ]] && dict=fuzz/dict/obj.dict
  [[ $t == sources ]] && dict=fuzz/dict/sources.dict
  [[ $t == texture ]] && dict=fuzz/dict/png.dict
  mkdir -p "$work" "$artifacts"
  echo "== fuzz_$t: $seconds s"
  # -timeout: one input past 25 s is a hang; -rss_limit_mb: past 2.5 GiB is runaway memory;
  # libFuzzer checks for leaks after each input that allocated more than it freed.
  local started=$build/fuzz-$t.started
  touch "$started"
  local mode_flags=()
  [[ ${FUZZ_FORK:-0} == 1 ]] && mode_flags=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$bin" "${mode_flags[@]}" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2560 -max_len=8192 \
    -dict="$dict" -artifact_prefix="$artifacts/" -print_final_stats=1 -print_funcs=0 \
    "$work" "fuzz/corpus/$t" > "$log" 2>&1
  local rc=$?
  local runs cov corpus faults=""
  if [[ ${FUZZ_FORK:-0} == 1 ]]; then
    # "#RUNS: cov: C ft: F corp: N exec/s E oom/timeout/crash: a/b/c time: Ts job: J"
    local last
    last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1)
    runs=${last%%:*}; runs=${runs#\#}
    cov=$(echo "$last" | grep -oE 'cov: [0-9]+' | cut -d' ' -f2)
    corpus=$(echo "$last" | grep -oE 'corp: [0-9]+' | cut -d' ' -f2)
    faults=", oom/timeout/crash: $(echo "$last" | grep -oE 'oom/timeout/crash: [0-9/]+' | cut -d' ' -f2)"
  else
    # "#RUNS  DONE  cov: C ft: F corp: N/SIZE ..." and stat::number_of_executed_units
    runs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
    local last
    last=$(grep -E '^#[0-9]+' "$log" | grep -E 'cov: ' | tail -1)
    cov=$(echo "$last" | grep -oE 'cov: [0-9]+' | cut -d' ' -f2)
    corpus=$(echo "$last" | grep -oE 'corp: [0-9]+' | cut -d' ' -f2)
  fi
  echo "   executions: ${runs:-0}, coverage: ${cov:-?} edges, corpus: ${corpus:-?}${faults}," \
       "libFuzzer exit $rc (log: $log)"
  local found=()
  mapfile -t found < <(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) -newer "$started" | sort)
  if [[ ${#found[@]} -gt 0 ]]; then
    echo "   faulting inputs, kept in $artifacts:"
    replay "$t" "${found[@]}"
    return 1
  fi
  [[ -n ${runs:-} ]] || { echo "   no progress line: see $log"; return 1; }
  return 0
}

mode=fuzz
seconds=60
if [[ ${1:-} == --seed ]]; then seed; exit 0; fi
if [[ ${1:-} == --regressions ]]; then mode=regressions; shift; fi
if [[ $mode == fuzz && ${1:-} =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (${all_targets[*]})" >&2; exit 2; }
done

build_fuzzers "${targets[@]}"
status=0
regressions "${targets[@]}" || status=1
if [[ $mode == fuzz ]]; then
  for t in "${targets[@]}"; do fuzz_one "$t" "$seconds" || status=1; done
fi
[[ $status -eq 0 ]] && echo "fuzz.sh: no faults" || echo "fuzz.sh: faults found (above)"
exit $status
