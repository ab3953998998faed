#!/usr/bin/env bash
# Another CMake project can consume srefl: install this build into a temporary prefix, then build
# and run tests/cmake_consumer against it with find_package(srefl); then the same project with
# add_subdirectory of the source tree (SREFL_CONSUMER_SKIP_SUBDIRECTORY=1 skips that half: it
# compiles the reference library again).
# Usage: cmake_consumer.sh SREFL_BINARY TESTS_DIR
set -euo pipefail
build=$(cd "$(dirname "$1")" && pwd)  # build/srefl sits at the build tree's top
tests=$2
# A sanitized build's library needs the sanitizer runtime at link time, which the package does
# not carry (the sanitizer flags are this project's build options, not usage requirements).
grep -q "^SREFL_SANITIZE:BOOL=ON" "$build/CMakeCache.txt" 2>/dev/null && { echo "sanitized build: skipped"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

cmake --install "$build" --prefix "$dir/prefix" >/dev/null
test -f "$dir/prefix/lib/cmake/srefl/sreflConfig.cmake" || { echo "FAIL: no sreflConfig.cmake installed"; exit 1; }
test -f "$dir/prefix/share/srefl/glsl/lib/point_irradiance.glsl" || { echo "FAIL: no GLSL installed"; exit 1; }
cmake -S "$tests/cmake_consumer" -B "$dir/installed" -DCMAKE_PREFIX_PATH="$dir/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$dir/installed" -j2 >/dev/null
out=$("$dir/installed/consumer")
echo "find_package: $out"
case "$out" in *"$dir/prefix/share/srefl/glsl"*) ;; *) echo "FAIL: SREFL_GLSL_DIR is not the installed copy"; exit 1 ;; esac

echo "find_package, srefl::reference: $("$dir/installed/consumer_reference")"
# srefl::reference alone: configured where OpenGL cannot be found, it still builds and runs.
cmake -S "$tests/cmake_consumer" -B "$dir/reference" -DCMAKE_PREFIX_PATH="$dir/prefix" -DCMAKE_BUILD_TYPE=Release \
    -DSREFL_CONSUMER_REFERENCE_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=TRUE >/dev/null
cmake --build "$dir/reference" -j2 >/dev/null
echo "find_package(srefl COMPONENTS reference), no OpenGL: $("$dir/reference/consumer_reference")"
if ldd "$dir/reference/consumer_reference" | grep -qE "lib(GL|EGL|OpenGL)"; then
    echo "FAIL: consumer_reference links OpenGL"; exit 1
fi

if [ "${SREFL_CONSUMER_SKIP_SUBDIRECTORY:-0}" != 1 ]; then
    cmake -S "$tests/cmake_consumer" -B "$dir/subdir" -DSREFL_SOURCE_DIR="$tests/.." -DCMAKE_BUILD_TYPE=Release >/dev/null
    # Generating proves srefl::host resolves (a missing ALIAS target fails there); the build is of
    # consumer_reference alone: the GL half compiles the same sources the find_package half ran.
    cmake --build "$dir/subdir" -j2 --target consumer_reference >/dev/null
    echo "add_subdirectory: srefl::host generated; srefl::reference: $("$dir/subdir/consumer_reference")"
fi
echo "cmake consumer: both ways work"
