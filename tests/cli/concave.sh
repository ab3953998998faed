#!/usr/bin/env bash
# Concave faces from the command line: a ring on the floor (scenes/ring_caustic.json) lit inside
# over its rim, GPU against --cpu; `points` gives no bounded patch; the inside of a ring is lit for
# `probe`; a light inside a reflector is valid; bad `side`s exit 2 naming the field.
#   concave.sh SREFL TESTS_DIR
set -u
SREFL="$1"
ROOT="$(cd "$2/.." && pwd)"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
. "$ROOT/tests/support/cli_expect.sh"

scene="$ROOT/scenes/ring_caustic.json"
expect 0 "" "$SREFL" floor "$scene" -o "$DIR/gpu.pfm" --extent -1.2 -1.2 1.2 1.2 --size 24 24
expect 0 "" "$SREFL" floor "$scene" -o "$DIR/cpu.pfm" --extent -1.2 -1.2 1.2 1.2 --size 24 24 --cpu
"$SREFL" compare "$DIR/gpu.pfm" "$DIR/cpu.pfm" >"$DIR/cmp" 2>&1 || fail "compare: $(cat "$DIR/cmp")"
# rel-L1 within 5e-2: the GPU's fold pixels take its 32 x 32 grid, the reference integrates the
# caustic's singularity (measured 1.9e-2; tests/gl/test_cylinder_inner_glsl.cpp says more).
awk '$1 == "rel_l1" { v = $2 } END { exit !(v != "" && v + 0 <= 5e-2) }' "$DIR/cmp" \
    || fail "GPU against --cpu: $(cat "$DIR/cmp")"
"$SREFL" points "$scene" >"$DIR/points.json" || fail "points"
grep -q '"bounded": false' "$DIR/points.json" || fail "points gives a bounded patch: $(cat "$DIR/points.json")"
grep -q '"side": "inner"' "$DIR/points.json" || fail "points does not say the face: $(cat "$DIR/points.json")"
# The ring's inside near the far wall (away from the light) is lit; a probe there is > 0.
printf -- '-0.6 0 -0.1 0 1 0\n' >"$DIR/recv.txt"
"$SREFL" probe "$scene" --points "$DIR/recv.txt" >"$DIR/probe.txt" 2>"$DIR/err" || fail "probe: $(cat "$DIR/err")"
awk '{ exit !($1 > 0) }' "$DIR/probe.txt" || fail "probe inside the ring: $(cat "$DIR/probe.txt")"

s() { printf '%s' "$2" >"$DIR/$1.json"; }
cyl='"type": "cylinder", "center": [0, 1, 0], "axis": [0, 1, 0], "radius": 1, "height": 1'
s bulb "{\"light\": {\"position\": [0, 1.2, 0]}, \"objects\": [{$cyl, \"side\": \"inner\"}]}"
expect 0 "" "$SREFL" floor "$DIR/bulb.json" -o "$DIR/bulb.pfm" --extent -2 -2 2 2 --size 8 8
s bulb_outer "{\"light\": {\"position\": [0, 1.2, 0]}, \"objects\": [{$cyl}]}"
expect 2 "objects\[0\]: light.position is inside the cylinder" "$SREFL" points "$DIR/bulb_outer.json"
s bad_side "{\"light\": {\"position\": [3, 1, 0]}, \"objects\": [{$cyl, \"side\": \"top\"}]}"
expect 2 '^srefl: .*: objects\[0\]\.side: must be "outer", "inner" or "both"$' "$SREFL" points "$DIR/bad_side.json"
s number_side "{\"light\": {\"position\": [3, 1, 0]}, \"objects\": [{$cyl, \"side\": 1}]}"
expect 2 'objects\[0\]\.side: must be' "$SREFL" points "$DIR/number_side.json"
for kind in '"type": "circle", "center": [0, 2, 0], "radius": 0.5' '"type": "sphere", "center": [0, 2, 0], "radius": 0.5'; do
    s side_on "{\"light\": {\"position\": [0.2, 1, 0]}, \"objects\": [{$kind, \"side\": \"inner\"}]}"
    expect 2 'objects\[0\]\.side: only cylinders and cones have a side' "$SREFL" points "$DIR/side_on.json"
done
s side_on_polygon "{\"light\": {\"position\": [0.2, 1, 0]}, \"objects\": [{\"type\": \"polygon\", \"vertices\": [[0,2,0],[1,2,0],[0,2,1]], \"side\": \"both\"}]}"
expect 2 'objects\[0\]\.side: only cylinders and cones have a side' "$SREFL" points "$DIR/side_on_polygon.json"

[ "$failures" -eq 0 ] && echo "concave: all passed"
exit $((failures > 0))
