#!/usr/bin/env bash
# Every composed shader through glslang: floor, view and library shaders for GLSL 330 core,
# GLSL ES 300 and Vulkan GLSL 450 (-V); the compute shaders for GLSL 430 core and Vulkan GLSL 450
# (ES 3.00 has no compute). Fails on any error or warning (naga's validate-glsl way). Then a
# shader broken on purpose in a library file: glslang's log, its locations named by the
# resolver's #line table, must name that file and line. Usage: validate.sh DUMP_SHADERS
set -euo pipefail
command -v glslangValidator >/dev/null || { echo "glslangValidator not installed"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$1" "$dir"
if [ "${SREFL_COMPOSE_ONLY:-0}" = 1 ]; then
    n=$(ls "$dir" | wc -l)
    echo "$n shaders composed (SREFL_COMPOSE_ONLY: glslang not run)"
    [ "$n" -gt 0 ]
    exit
fi
failed=0
checked=0
for f in "$dir"/*; do
    stage=${f##*.}
    flags=()
    case "$f" in *.vk450.*) flags=(-V -o /dev/null) ;; esac
    if ! out=$(glslangValidator "${flags[@]}" --stdin -S "$stage" < "$f" 2>&1) || grep -qiE "error|warning" <<<"$out"; then
        echo "FAILED: $(basename "$f")"
        echo "$out" | "$1" --name-lines | head -20
        failed=$((failed + 1))
    fi
    checked=$((checked + 1))
done
echo "$checked shaders checked, $failed failed"
for target in gl330 es300 vk450 gl430; do
    n=$(ls "$dir" | grep -c "\.$target\.") || true
    echo "  $target: $n"
    [ "$n" -gt 0 ] || failed=$((failed + 1))
done

broken=$(mktemp -d)
trap 'rm -rf "$dir" "$broken"' EXIT
where=$("$1" --broken "$broken")
log=$(glslangValidator --stdin -S frag < "$broken/broken.gl330.frag" 2>&1 || true)
named=$("$1" --name-lines <<<"$log")
if grep -q "ERROR: $where:" <<<"$named"; then
    echo "broken shader: glslang names $where"
else
    echo "FAILED: the broken shader's log does not name $where:"
    echo "$named" | head -10
    failed=$((failed + 1))
fi
[ "$checked" -gt 0 ] && [ "$failed" -eq 0 ]
