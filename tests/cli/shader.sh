#!/usr/bin/env bash
# `srefl shader` (issue 6): the composed floor shader holds only what the scene uses, and passes
# glslang for every target as printed. Usage: shader.sh SREFL TESTS_DIR
set -uo pipefail
srefl=$1
tests=$2
command -v glslangValidator >/dev/null || { echo "glslangValidator not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for target in gl330 es300 vk450; do
    for method in exact paper; do
        for scene in circle/offset_x.json sphere/zl.json multi/three_lights_five_objects.json; do
            "$srefl" shader "$tests/scenes/$scene" --target "$target" --method "$method" > "$tmp/s.frag" ||
                fail "srefl shader $scene --target $target exited $?"
            flags=()
            [ "$target" = vk450 ] && flags=(-V -o "$tmp/s.spv")
            out=$(glslangValidator "${flags[@]}" "$tmp/s.frag" 2>&1) || fail "glslang rejects $scene $target $method: $out"
            grep -qiE "warning|error" <<<"$out" && fail "glslang warns on $scene $target $method: $out"
            case $scene in
                circle/*) grep -qi sphere "$tmp/s.frag" && fail "a circle-only shader ($target $method) mentions sphere" ;;
                sphere/*) grep -qi circle "$tmp/s.frag" && fail "a sphere-only shader ($target $method) mentions circle" ;;
                multi/*) grep -q "srefl_floor_circles" "$tmp/s.frag" && grep -q "srefl_floor_spheres" "$tmp/s.frag" ||
                    fail "the multi-object shader lacks a kind" ;;
            esac
            head -1 "$tmp/s.frag" | grep -q '^#version' || fail "the shader does not start with #version"
        done
    done
done
# The splat has no floor shader: a usage error (exit 2, one line), not a shader of the exact method.
"$srefl" shader "$tests/scenes/circle/offset_x.json" --method splat >"$tmp/out" 2>"$tmp/err"
rc=$?
[ $rc -eq 2 ] || fail "shader --method splat exited $rc"
[ "$(cat "$tmp/err")" = "srefl: shader --method: paper or exact (splat has no floor shader)" ] || fail "shader --method splat: $(cat "$tmp/err")"
# Light above the only disc: nothing reaches the floor, so no object code at all.
"$srefl" shader "$tests/scenes/circle/light_above.json" > "$tmp/none.frag" || fail "light_above"
grep -qi -e circle -e sphere "$tmp/none.frag" && fail "a scene whose object cannot reach the floor still compiles it in"
echo "ok"
