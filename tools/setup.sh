#!/usr/bin/env bash
# Installs what srefl needs from Debian's packages, only what is missing; then three.js for
# web/three (pinned by web/three/package-lock.json) if web/three/node_modules lacks it.
# Idempotent: when everything is present it only runs dpkg-query and a file test (well under a second).
set -euo pipefail
packages=(
  build-essential cmake pkg-config          # compiler and build
  libglm-dev nlohmann-json3-dev libpng-dev  # math, scene files, PNG output
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri  # EGL headless on Mesa (llvmpipe)
  libglfw3-dev xvfb xauth                   # the interactive window, and a display for its tests
  glslang-tools                             # shader validation, GLSL to SPIR-V (glslangValidator -V)
  chromium                                  # the WebGL 2 client: headless, ANGLE on SwiftShader (tests/web)
  mesa-vulkan-drivers libvulkan-dev         # the Vulkan client: lavapipe, headers and loader (host/vk)
  vulkan-tools spirv-tools                  # vulkaninfo and spirv-val, to diagnose the Vulkan client
  libgtest-dev                              # unit tests
  clang libclang-rt-14-dev                  # libFuzzer and sanitizers
  python3                                   # the screenshot checks of the CLI tests (standard library only)
)
missing=()
# npm, for three.js below: Debian's unless one is there already (a nodejs of its own bundles it).
command -v npm >/dev/null || packages+=(npm)
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "srefl setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The only download: the pages load three from this folder, nothing at build or run time.
three="$(cd "$(dirname "$0")/.." && pwd)/web/three"
if [ ! -f "$three/node_modules/three/package.json" ]; then
  echo "srefl setup: installing three.js into web/three/node_modules" >&2
  # Not fatal here: without it the build and every other test still run, and web_three_floor
  # says what is missing.
  npm ci --prefix "$three" --no-audit --no-fund --silent ||
    echo "srefl setup: npm could not install three.js into web/three (web_three_floor will fail)" >&2
fi
