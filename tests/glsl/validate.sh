#!/usr/bin/env bash
# Every composed shader through glslang, for GLSL 330 core, GLSL ES 300 and Vulkan GLSL 450 (-V):
# fails on any error or warning (naga's validate-glsl way). Usage: validate.sh DUMP_SHADERS
set -euo pipefail
command -v glslangValidator >/dev/null || { echo "glslangValidator not installed"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$1" "$dir"
failed=0
checked=0
for f in "$dir"/*; do
    stage=${f##*.}
    flags=()
    case "$f" in *.vk450.*) flags=(-V -o /dev/null) ;; esac
    if ! out=$(glslangValidator "${flags[@]}" --stdin -S "$stage" < "$f" 2>&1) || grep -qiE "error|warning" <<<"$out"; then
        echo "FAILED: $(basename "$f")"
        echo "$out" | head -20
        failed=$((failed + 1))
    fi
    checked=$((checked + 1))
done
echo "$checked shaders checked, $failed failed"
[ "$checked" -gt 0 ] && [ "$failed" -eq 0 ]
