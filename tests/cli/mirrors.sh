#!/usr/bin/env bash
# Polygons and cylinders end to end (contract "More mirrors"): invalid outlines and cylinders exit
# 2 naming the field; `points` prints a polygon's patch and a cylinder's method; `floor --cpu`
# maps them; the GPU commands of this build refuse them with one line and exit 2.
set -u
SREFL="$1"
SRC="$2"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"

polygon() {  # polygon NAME VERTICES
    printf '{"light": {"position": [0.1, 1, 0]}, "objects": [{"type": "polygon", "vertices": %s}]}\n' "$2" >"$DIR/$1.json"
}
polygon off_plane '[[-1, 2, -1], [1, 2, -1], [1, 2.001, 1], [-1, 2, 1]]'
polygon non_convex '[[-1, 2, -1], [1, 2, -1], [0, 2, -0.5], [1, 2, 1], [-1, 2, 1]]'
polygon repeated '[[-1, 2, -1], [1, 2, -1], [1, 2, -1], [1, 2, 1]]'
polygon collinear '[[-1, 2, -1], [0, 2, -1], [1, 2, -1], [1, 2, 1]]'
polygon two '[[-1, 2, -1], [1, 2, -1]]'
for name in off_plane non_convex repeated collinear two; do
    expect 2 "^srefl: $DIR/$name.json: objects\[0\]\.vertices: " "$SREFL" points "$DIR/$name.json"
done
printf '{"light": {"position": [0, 1, 0]}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": [0, 0, 0], "radius": 0.5, "height": 1}]}\n' >"$DIR/zero_axis.json"
expect 2 "^srefl: $DIR/zero_axis.json: objects\[0\]\.axis: " "$SREFL" points "$DIR/zero_axis.json"
# An axis of any non-zero size is normalized, as a circle's normal is (1e-300 and a denormal).
for axis in '[1e-300, 0, 0]' '[1e-300, 1e-300, 0]' '[5e-324, 0, 0]'; do
    printf '{"light": {"position": [0, 1, 0]}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": %s, "radius": 0.5, "height": 1}]}\n' "$axis" >"$DIR/tiny_axis.json"
    expect 0 "" "$SREFL" points "$DIR/tiny_axis.json"
done
printf '{"light": {"position": [0, 2.1, 0.2]}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": [0, 0, 1], "radius": 0.5, "height": 1}]}\n' >"$DIR/inside.json"
expect 2 "^srefl: $DIR/inside.json: objects\[0\]: light\.position is inside the cylinder" "$SREFL" points "$DIR/inside.json"

# points: the patch polygon of a bounded square (4 floor points), a cylinder's method.
expect 0 "" "$SREFL" points "$SRC/scenes/polygon/square_horizontal.json"
python3 - "$DIR/out" <<'PY' || fail "points of the square"
import json, sys
e = json.load(open(sys.argv[1]))[0]
assert e["type"] == "polygon" and e["bounded"] is True and len(e["patch"]) == 4, e
assert all(abs(p[1]) == 0.0 for p in e["patch"]) and len(e["virtual_light"]) == 3, e
PY
expect 0 "" "$SREFL" points "$SRC/scenes/cylinder/horizontal_light_below.json"
grep -q '"paper_method"' "$DIR/out" || fail "a cylinder's points do not say what --method paper uses"

# floor --cpu maps them (finite, some light); the GPU path refuses them in this build.
for s in polygon/hexagon_tilted cylinder/oblique_light_below; do
    expect 0 "" "$SREFL" floor "$SRC/scenes/$s.json" -o "$DIR/m.pfm" --extent -3 -3 3 3 --size 16 16 --cpu
    expect 0 "" "$SREFL" floor "$SRC/scenes/$s.json" -o "$DIR/p.pfm" --extent -3 -3 3 3 --size 16 16 --cpu --method paper
done
# The GPU floor pass and `srefl shader` take them (tests/gl/test_mirror_floor_pixels.cpp checks the pixels).
expect 0 "" "$SREFL" floor "$SRC/scenes/polygon/square_horizontal.json" -o "$DIR/g.pfm" --size 8 8
expect 0 "" "$SREFL" shader "$SRC/scenes/polygon/square_horizontal.json" --method paper
grep -q "srefl_floor_polygon_paper" "$DIR/out" || fail "srefl shader --method paper: no polygon patches"
expect 0 "" "$SREFL" shader "$SRC/scenes/cylinder/horizontal_light_below.json"
grep -q "srefl_cylinder_irradiance_exact" "$DIR/out" || fail "srefl shader: no cylinder term"
expect 2 "objects\[0\]: --method splat takes polygon objects with --cpu only in this build$" \
    "$SREFL" floor "$SRC/scenes/polygon/square_horizontal.json" -o "$DIR/g.pfm" --size 8 8 --method splat
# A plate far below float32's resolution where it sits relative to the map's centre (0, -1) (1e-9
# and 1e-20 wide, 1e-8 at (1, 2, 1)) is not a mirror without end on the GPU: beside a disc, the
# map is the disc's (as --cpu), and probes away from its patch read 0 (they read 0.11 when its
# outline rounded to one point).
plate() {  # plate NAME HALF-WIDTH X Z
    python3 - "$DIR/$1.json" "$2" "$3" "$4" <<'PY'
import json, sys
w, x, z = (float(a) for a in sys.argv[2:])
square = [[x - w, 2, z - w], [x + w, 2, z - w], [x + w, 2, z + w], [x - w, 2, z + w]]
disc = {"type": "circle", "center": [-1, 2, -1], "radius": 0.5}
json.dump({"light": {"position": [0.1, 1, 0]}, "objects": [{"type": "polygon", "vertices": square}, disc]}, open(sys.argv[1], "w"))
PY
}
plate plate_1e-9 5e-10 1 1
plate plate_1e-20 5e-21 0 0
plate plate_1e-8 5e-9 1 1
for p in plate_1e-9 plate_1e-20 plate_1e-8; do
    expect 0 "" "$SREFL" floor "$DIR/$p.json" -o "$DIR/$p.cpu.pfm" --extent -4 -4 4 2 --size 32 32 --cpu
    expect 0 "" "$SREFL" floor "$DIR/$p.json" -o "$DIR/$p.gpu.pfm" --extent -4 -4 4 2 --size 32 32
    read -r _ l1 _ _ _ _ _ < <("$SREFL" compare "$DIR/$p.gpu.pfm" "$DIR/$p.cpu.pfm")
    python3 -c "import sys; sys.exit(0 if $l1 < 1e-4 else 1)" || fail "$p: the GPU map is not the disc's alone: rel_l1 $l1"
done
printf '1 0 1 0 1 0\n3 0 3 0 1 0\n-1 0 2 0 1 0\n0 0 0 0 1 0\n' >"$DIR/plate_points.txt"
expect 0 "" "$SREFL" probe "$DIR/plate_1e-8.json" --points "$DIR/plate_points.txt"
[ "$(tr '\n' ' ' <"$DIR/out")" = "0 0 0 0 " ] || fail "probes away from a 1e-8 plate's patch: $(tr '\n' ' ' <"$DIR/out")"

# render draws them as mirrors (a polygon as a triangle fan, a cylinder as an open tube).
expect 0 "" "$SREFL" render "$SRC/scenes/cylinder/can_and_plate.json" -o "$DIR/g.png" --size 64 48

# More polygons than the floor shader's 16 KiB block holds: exit 2 naming objects, at load.
python3 - "$DIR/many.json" <<'PY'
import json, sys
poly = {"type": "polygon", "vertices": [[0, 2, 0], [0.1, 2, 0], [0.1, 2, 0.1]]}
json.dump({"light": {"position": [0, 1, 0], "intensity": 1}, "objects": [poly] * 57}, open(sys.argv[1], "w"))
PY
expect 2 "^srefl: .*many.json: objects: at most 56 polygons \(has 57\)$" "$SREFL" floor "$DIR/many.json" -o "$DIR/g.pfm" --cpu

[ "$failures" -eq 0 ] && echo "mirrors: all passed"
exit $((failures > 0))
