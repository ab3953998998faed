#!/usr/bin/env bash
# Fuzzes the scene loader and `srefl points` (fuzz/fuzz_scene.cpp) for a bounded time (issue 5):
#   tools/fuzz.sh [SECONDS]      (default 60)
# Builds build-fuzz/ with clang, libFuzzer, AddressSanitizer and UBSan (-DSREFL_FUZZ=ON), then
# runs on a copy of the seed corpus fuzz/corpus/ (valid and invalid scenes; the copy keeps the
# repository clean). Exit 0: no crash, no sanitizer report, no uncaught exception; else nonzero,
# with the reproducer left in build-fuzz/ (crash-*, leak-*, timeout-*).
set -euo pipefail
SECONDS_TO_RUN="${1:-60}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build-fuzz"
CC="${CC:-clang}" CXX="${CXX:-clang++}"
command -v "$CXX" >/dev/null || { echo "fuzz.sh: $CXX not found (apt-get install clang)"; exit 2; }

cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$CC" \
      -DCMAKE_CXX_COMPILER="$CXX" -DSREFL_FUZZ=ON -DSREFL_TESTS=OFF >/dev/null
cmake --build "$BUILD" --target fuzz_scene -j"$(nproc)" >/dev/null

CORPUS="$BUILD/corpus"
mkdir -p "$CORPUS"
cp "$ROOT"/fuzz/corpus/* "$CORPUS"/
cd "$BUILD"
# -max_len: scene files are small; -rss_limit_mb: a runaway allocation is a finding.
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ./fuzz_scene -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
    -dict="$ROOT/fuzz/scene.dict" -print_final_stats=1 "$CORPUS"
echo "fuzz.sh: clean after ${SECONDS_TO_RUN}s"
