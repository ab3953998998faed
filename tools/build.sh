#!/usr/bin/env bash
# Installs what is missing (tools/setup.sh), then builds build/srefl (contract: "Set-up").
# Usage: tools/build.sh [BUILD_DIR [extra cmake arguments]]
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
dir=${1:-build}
shift || true
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$dir" -j"$(nproc)" >/dev/null
