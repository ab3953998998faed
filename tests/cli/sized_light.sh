#!/usr/bin/env bash
# Lights with a size at the command line (contract: "Lights with a size"): the scenes of
# tests/scenes/sized/ give a finite --cpu floor map and points (a horizontal disc's penumbra); a
# light sphere that meets an object or the floor is exit 2 naming light.radius / lights[k].radius;
# the GPU passes take the radius: floor without --cpu (exact and splat) and render are exit 0 (their
# maps against the exact integral: tests/gl/test_floor_sized.cpp, tests/gl/test_splat_pixels.cpp).
set -u
SREFL="$1"
SCENES="$2/scenes/sized"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"

for s in "$SCENES"/*.json; do
    expect 0 "" "$SREFL" floor "$s" -o "$DIR/map.pfm" --extent -4 -4 4 4 --size 8 8 --cpu
    expect 0 "" "$SREFL" points "$s"
    expect 0 "" "$SREFL" floor "$s" -o "$DIR/map.pfm" --extent -4 -4 4 4 --size 8 8
    expect 0 "" "$SREFL" render "$s" -o "$DIR/view.png" --size 8 8
    expect 0 "" "$SREFL" floor "$s" -o "$DIR/map.pfm" --extent -4 -4 4 4 --size 8 8 --method splat --samples 1000
done
expect 0 "" "$SREFL" points "$SCENES/disc_below.json"
grep -q '"penumbra"' "$DIR/out" || fail "points gave no penumbra for a horizontal disc"

printf '{"light": {"position": [0, 1.2, 0], "radius": 0.81}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]}' >"$DIR/meets_disc.json"
expect 2 "^srefl: $DIR/meets_disc.json: light\.radius: .*meets objects\[0\]" "$SREFL" points "$DIR/meets_disc.json"
printf '{"lights": [{"position": [3, 1, 0]}, {"position": [0, 1, 0], "radius": 0.6}], "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]}' >"$DIR/meets_sphere.json"
expect 2 "^srefl: $DIR/meets_sphere.json: lights\[1\]\.radius: .*meets objects\[0\]" "$SREFL" points "$DIR/meets_sphere.json"
printf '{"light": {"position": [3, 0.4, 0], "radius": 0.5}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]}' >"$DIR/meets_floor.json"
expect 2 "^srefl: $DIR/meets_floor.json: light\.radius: .*floor" "$SREFL" points "$DIR/meets_floor.json"

# A light sphere wholly under the floor does not meet it: a valid scene that lights nothing, in
# every pass (no NaN), and points says why.
printf '{"light": {"position": [0, -1, 0], "radius": 0.5}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}, {"type": "polygon", "vertices": [[1, 2, 1], [2, 2, 1], [2, 2, 2]]}, {"type": "sphere", "center": [-2, 2, 0], "radius": 0.5}]}' >"$DIR/under.json"
expect 0 "" "$SREFL" points "$DIR/under.json"
grep -q '"reflects": true' "$DIR/out" && fail "a light under the floor reflects"
grep -q '"reason"' "$DIR/out" || fail "points does not say why a light under the floor lights nothing"
printf '0 0 0 0 1 0\n0 3 0 0 -1 0\n1 1 0 -1 0 0\n' >"$DIR/under.txt"
for cpu in --cpu ""; do
    for method in exact paper; do
        expect 0 "" "$SREFL" floor "$DIR/under.json" -o "$DIR/under.pfm" --extent -4 -4 4 4 --size 8 8 --method $method $cpu
        python3 -c "import sys; d = open(sys.argv[1], 'rb').read(); sys.exit(0 if d.endswith(bytes(256)) else 1)" "$DIR/under.pfm" ||
            fail "floor $method $cpu: the light under the floor lights something (or NaN)"
        expect 0 "" "$SREFL" probe "$DIR/under.json" --points "$DIR/under.txt" --method $method $cpu
        [ "$(tr '\n' ' ' <"$DIR/out")" = "0 0 0 " ] || fail "probe $method $cpu under the floor: $(tr '\n' ' ' <"$DIR/out")"
    done
done
expect 0 "" "$SREFL" render "$DIR/under.json" -o "$DIR/under.png" --size 8 8
[ "$failures" -eq 0 ] && echo "sized_light: all passed"
exit $((failures > 0))
