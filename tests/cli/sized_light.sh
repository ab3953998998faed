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

[ "$failures" -eq 0 ] && echo "sized_light: all passed"
exit $((failures > 0))
