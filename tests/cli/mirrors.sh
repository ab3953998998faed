#!/usr/bin/env bash
# Polygons and cylinders end to end (contract "More mirrors"): invalid outlines and cylinders exit
# 2 naming the field; `points` prints a polygon's patch and a cylinder's method; `floor --cpu`
# maps them; the GPU commands of this build refuse them with one line and exit 2.
set -u
SREFL="$1"
SRC="$2"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {  # expect CODE PATTERN CMD...: as tests/cli/exit_codes.sh
    local code="$1" pattern="$2"
    shift 2
    "$@" >"$DIR/out" 2>"$DIR/err"
    local rc=$?
    [ "$rc" -eq "$code" ] || { fail "$* -> exit $rc, expected $code: $(head -c 300 "$DIR/err")"; return; }
    if [ -n "$pattern" ]; then
        [ "$(wc -l <"$DIR/err")" -eq 1 ] || fail "$* -> stderr is not one line: $(cat "$DIR/err")"
        grep -Eq "$pattern" "$DIR/err" || fail "$* -> stderr \"$(cat "$DIR/err")\" does not match /$pattern/"
    fi
}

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
expect 2 "^srefl: .*/square_horizontal.json: objects\[0\]: polygon objects need --cpu in this build$" \
    "$SREFL" floor "$SRC/scenes/polygon/square_horizontal.json" -o "$DIR/g.pfm" --size 8 8
expect 2 "cylinder objects need --cpu in this build$" \
    "$SREFL" render "$SRC/scenes/cylinder/horizontal_light_below.json" -o "$DIR/g.png" --size 8 8
expect 2 "polygon objects need --cpu in this build$" "$SREFL" shader "$SRC/scenes/polygon/square_horizontal.json"

[ "$failures" -eq 0 ] && echo "mirrors: all passed"
exit $((failures > 0))
