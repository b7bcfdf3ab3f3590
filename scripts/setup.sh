#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks (apt-get only), then configures and builds.
# Idempotent: packages already present are not touched, and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake g++ make pkg-config clang-format
  glslang-dev glslang-tools spirv-tools libspirv-cross-c-shared-dev spirv-cross
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglm-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libtomlplusplus-dev libpng-dev libpugixml-dev
  libassimp-dev
  libtree-sitter-dev libgumbo-dev
  dpkg-dev file lintian zsh python3-yaml
  libcairo2-dev fonts-dejavu-core
  chromium
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm fetches the tree-sitter grammars at configure time (sources/CMakeLists.txt); a machine
# that has Node.js from elsewhere has npm with it.
command -v npm >/dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_TYPE="${SHADECHECK_BUILD_TYPE:-RelWithDebInfo}"
cmake -S . -B build -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DSHADECHECK_WERROR=ON >/dev/null
cmake --build build -j2
