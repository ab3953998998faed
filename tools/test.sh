#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test; then again with
# AddressSanitizer and UBSan. A missing OpenGL context fails the GL tests here (SREFL_REQUIRE_GL).
set -euo pipefail
cd "$(dirname "$0")/.."
export SREFL_REQUIRE_GL=1
echo "== Release build and tests" >&2
tools/build.sh build
(cd build && ctest --output-on-failure -j"$(nproc)")
echo "== AddressSanitizer + UBSan build and tests" >&2
tools/build.sh build-asan -DSREFL_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
# Mesa's llvmpipe keeps some allocations to process exit: leaks are not checked, errors are.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd build-asan && ctest --output-on-failure -j"$(nproc)")
echo "== all tests passed" >&2
