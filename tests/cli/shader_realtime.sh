#!/usr/bin/env bash
# `srefl shader --realtime` (issue 25): the camera view's one-pass floor that render and view
# compile by default, and with --vertex its vertex shader; both pass glslang as printed, differ
# from the map pass's, and --vertex alone still prints the map's full-screen vertex shader.
# Usage: shader_realtime.sh SREFL TESTS_DIR
set -uo pipefail
srefl=$1
tests=$2
command -v glslangValidator >/dev/null || { echo "glslangValidator not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for scene in circle/offset_x.json sphere/zl.json multi/three_lights_five_objects.json; do
    for target in gl330 vk450; do
        flags=()
        [ "$target" = vk450 ] && flags=(-V -o "$tmp/s.spv")
        "$srefl" shader "$tests/scenes/$scene" --target $target --realtime > "$tmp/view.frag" || fail "--realtime $scene exited $?"
        "$srefl" shader "$tests/scenes/$scene" --target $target --realtime --vertex > "$tmp/view.vert" ||
            fail "--realtime --vertex $scene exited $?"
        "$srefl" shader "$tests/scenes/$scene" --target $target > "$tmp/map.frag" || fail "map $scene exited $?"
        "$srefl" shader "$tests/scenes/$scene" --target $target --vertex > "$tmp/map.vert" || fail "--vertex $scene exited $?"
        for f in view.frag view.vert map.vert; do
            out=$(glslangValidator "${flags[@]}" "$tmp/$f" 2>&1) || fail "glslang rejects $f of $scene ($target): $out"
        done
        cmp -s "$tmp/view.frag" "$tmp/map.frag" && fail "--realtime prints the map's fragment shader ($scene)"
        cmp -s "$tmp/view.vert" "$tmp/map.vert" && fail "--realtime --vertex prints the map's vertex shader ($scene)"
        grep -q "floor/fullscreen.vert.glsl" "$tmp/map.vert" || fail "--vertex is no longer the full-screen vertex shader"
        grep -q "view/floor.vert.glsl" "$tmp/view.vert" || fail "--realtime --vertex is not the view's vertex shader"
        grep -q "view/floor.frag.glsl" "$tmp/view.frag" || fail "--realtime is not the view's floor shader"
    done
done
# The view's size is the option's: accepted; the map's --extent is not an option of the view.
"$srefl" shader "$tests/scenes/sphere/zl.json" --realtime --size 320 200 > /dev/null || fail "--realtime --size exited $?"
"$srefl" shader "$tests/scenes/sphere/zl.json" --realtime --extent 0 0 1 1 > /dev/null 2>&1
[ $? -eq 2 ] || fail "--realtime --extent should be a usage error (2)"
echo "ok"
