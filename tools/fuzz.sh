#!/usr/bin/env bash
# Fuzzes the readers of user input for a bounded time each (issues 5, 16):
#   tools/fuzz.sh [SECONDS] [TARGET...]      (default 60 s each; targets: scene catalog pfm)
# fuzz_scene: the scene loader and `srefl points` (fuzz/fuzz_scene.cpp, seeds fuzz/corpus/);
# fuzz_catalog: the stability catalog's reader (fuzz/corpus_catalog/); fuzz_pfm: the PFM reader
# (fuzz/corpus_pfm/). Builds build-fuzz/ with clang, libFuzzer, AddressSanitizer and UBSan
# (-DSREFL_FUZZ=ON), then runs each on a copy of its seed corpus (the copy keeps the repository
# clean). Exit 0: no crash, no sanitizer report, no uncaught exception, no allocation past
# -rss_limit_mb; else nonzero, with the reproducer left in build-fuzz/ (crash-*, leak-*, oom-*).
set -euo pipefail
SECONDS_TO_RUN="${1:-60}"
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(scene catalog pfm)
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build-fuzz"
CC="${CC:-clang}" CXX="${CXX:-clang++}"
command -v "$CXX" >/dev/null || { echo "fuzz.sh: $CXX not found (apt-get install clang)"; exit 2; }

cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$CC" \
      -DCMAKE_CXX_COMPILER="$CXX" -DSREFL_FUZZ=ON -DSREFL_TESTS=OFF >/dev/null
cmake --build "$BUILD" --target "${TARGETS[@]/#/fuzz_}" -j"$(nproc)" >/dev/null

for t in "${TARGETS[@]}"; do
    case "$t" in
        scene) seeds=corpus dict=scene.dict max_len=4096 ;;
        catalog) seeds=corpus_catalog dict=catalog.dict max_len=4096 ;;
        pfm) seeds=corpus_pfm dict=pfm.dict max_len=4096 ;;
        *) echo "fuzz.sh: unknown target $t (scene, catalog, pfm)"; exit 2 ;;
    esac
    CORPUS="$BUILD/corpus_$t"
    mkdir -p "$CORPUS"
    cp "$ROOT"/fuzz/"$seeds"/* "$CORPUS"/
    # -rss_limit_mb: a runaway allocation (a header asking for GiB) is a finding.
    (cd "$BUILD" && ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
        ./fuzz_"$t" -max_total_time="$SECONDS_TO_RUN" -max_len="$max_len" -rss_limit_mb=2048 -malloc_limit_mb=1024 \
        -timeout=10 -dict="$ROOT/fuzz/$dict" -print_final_stats=1 "$CORPUS")
    echo "fuzz.sh: fuzz_$t clean after ${SECONDS_TO_RUN}s"
done
