#!/usr/bin/env bash
# Rough mirrors at the command line (docs/physics.md "Rough mirrors"): a bad roughness is exit 2
# naming objects[i].roughness; "roughness": 0 gives the same bytes as no key; the paper method
# says once on stderr that it ignores roughness; points says the rough term is not bounded; a
# rough disc's map is smooth where the perfect one has an edge and keeps its energy.
set -u
SREFL="$1"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"

s() { printf '%s' "$2" >"$DIR/$1.json"; }  # s NAME JSON
scene() {  # scene NAME ROUGHNESS-KEY: a disc and a sphere, the second object's key as given
    s "$1" "{\"light\": {\"position\": [0.3, 1.2, 0.1]}, \"objects\": [{\"type\": \"circle\", \"center\": [0, 2, 0], \"radius\": 0.5}, {\"type\": \"sphere\", \"center\": [2.5, 1, 0], \"radius\": 0.4$2}]}"
}

# 1. Bad values: outside [0, 0.5], not finite, not a number.
scene neg ', "roughness": -1'
expect 2 '^srefl: .*/neg\.json: objects\[1\]\.roughness: must be in \[0, 0\.5\], is -1$' "$SREFL" points "$DIR/neg.json"
scene big ', "roughness": 0.6'
expect 2 '^srefl: .*/big\.json: objects\[1\]\.roughness: must be in \[0, 0\.5\], is 0\.6$' "$SREFL" points "$DIR/big.json"
scene nan ', "roughness": NaN'
expect 2 '^srefl: .*/nan\.json: objects\[1\]\.roughness: must be finite$' "$SREFL" points "$DIR/nan.json"
scene inf ', "roughness": Infinity'
expect 2 '^srefl: .*/inf\.json: objects\[1\]\.roughness: must be finite$' "$SREFL" floor "$DIR/inf.json" -o "$DIR/x.pfm" --cpu --size 4 4
scene str ', "roughness": "0.1"'
expect 2 '^srefl: .*/str\.json: objects\[1\]\.roughness: must be a number$' "$SREFL" probe "$DIR/str.json" --points /dev/null --cpu
s poly '{"light": {"position": [0, 1, 0]}, "objects": [{"type": "polygon", "vertices": [[0, 2, 0], [1, 2, 0], [0, 2, 1]], "roughness": 0.51}]}'
expect 2 '^srefl: .*/poly\.json: objects\[0\]\.roughness: must be in \[0, 0\.5\], is 0\.51$' "$SREFL" points "$DIR/poly.json"
s cyl '{"light": {"position": [0, 3, 0]}, "objects": [{"type": "cylinder", "center": [0, 1, 0], "axis": [1, 0, 0], "radius": 0.3, "height": 1, "roughness": null}]}'
expect 2 '^srefl: .*/cyl\.json: objects\[0\]\.roughness: must be a number$' "$SREFL" points "$DIR/cyl.json"
# A rough concave face: the rough route integrates the outer face only (a rough ring at alpha 1e-6
# came out rel-L1 1.87 from the perfect ring), so it is refused, for cylinders and cones alike.
s ring '{"light": {"position": [2.2, 1.3, 0.4]}, "objects": [{"type": "cylinder", "center": [0, 0.3, 0], "axis": [0, 1, 0], "radius": 1, "height": 0.6, "side": "inner", "roughness": 1e-6}]}'
expect 2 '^srefl: .*/ring\.json: objects\[0\]\.roughness: a rough inner face is not in this build: roughness 0 or "side": "outer"$' "$SREFL" floor "$DIR/ring.json" -o "$DIR/x.pfm" --cpu --size 4 4
s shade '{"light": {"position": [0.08, 1.05, 0]}, "objects": [{"type": "cone", "center": [0, 1.15, 0], "axis": [0, 1, 0], "height": 0.5, "radii": [0.45, 0.2], "side": "both", "roughness": 0.1}]}'
expect 2 '^srefl: .*/shade\.json: objects\[0\]\.roughness: a rough inner face is not in this build: roughness 0 or "side": "outer"$' "$SREFL" render "$DIR/shade.json" -o "$DIR/x.png" --size 4 4

# 2. roughness 0 is the perfect mirror: the same bytes, CPU and GPU alike, probe and points too.
scene plain ''
scene zero ', "roughness": 0'
printf '0.5 0 0.2 0 1 0\n-2 0.3 0 1 0 0\n' >"$DIR/pts.txt"
for cpu in --cpu ""; do
    "$SREFL" floor "$DIR/plain.json" -o "$DIR/plain.pfm" --size 24 24 $cpu 2>"$DIR/err"
    rc=$?
    [ "$rc" -eq 3 ] && { echo "note: no OpenGL context, the GPU half is not checked"; continue; }
    [ "$rc" -eq 0 ] || { fail "floor $cpu: $(cat "$DIR/err")"; continue; }
    "$SREFL" floor "$DIR/zero.json" -o "$DIR/zero.pfm" --size 24 24 $cpu || fail "floor $cpu roughness 0"
    cmp -s "$DIR/plain.pfm" "$DIR/zero.pfm" || fail "floor $cpu: roughness 0 differs from no roughness"
    "$SREFL" probe "$DIR/plain.json" --points "$DIR/pts.txt" $cpu >"$DIR/p1" 2>/dev/null
    "$SREFL" probe "$DIR/zero.json" --points "$DIR/pts.txt" $cpu >"$DIR/p2" 2>/dev/null
    cmp -s "$DIR/p1" "$DIR/p2" || fail "probe $cpu: roughness 0 differs from no roughness"
done
"$SREFL" points "$DIR/plain.json" >"$DIR/pt1"
"$SREFL" points "$DIR/zero.json" >"$DIR/pt2"
cmp -s "$DIR/pt1" "$DIR/pt2" || fail "points: roughness 0 differs from no roughness"

# 3. The paper method ignores roughness, and says so once (two rough objects, one line).
s rough '{"light": {"position": [0.3, 1.2, 0.1]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "roughness": 0.1}, {"type": "sphere", "center": [2.5, 1, 0], "radius": 0.4, "roughness": 0.2}]}'
expect 0 '^srefl: note: the paper method ignores roughness' "$SREFL" floor "$DIR/rough.json" -o "$DIR/paper_rough.pfm" --size 24 24 --cpu --method paper
"$SREFL" floor "$DIR/plain.json" -o "$DIR/paper_plain.pfm" --size 24 24 --cpu --method paper 2>"$DIR/err"
[ -s "$DIR/err" ] && fail "the paper method on a scene without roughness says: $(cat "$DIR/err")"
cmp -s "$DIR/paper_rough.pfm" "$DIR/paper_plain.pfm" || fail "the paper method's map depends on roughness"
expect 0 '^srefl: note: the paper method ignores roughness' "$SREFL" probe "$DIR/rough.json" --points "$DIR/pts.txt" --cpu --method paper

# 4. points: the rough term is not bounded, and says so; the perfect one says nothing of it.
"$SREFL" points "$DIR/rough.json" >"$DIR/out" || fail "points on a rough scene"
python3 - "$DIR/out" "$DIR/pt1" <<'PY' || fail "points on rough mirrors: $(head -c 400 "$DIR/out")"
import json, sys
rough, plain = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert [o["roughness"] for o in rough] == [0.1, 0.2]
assert all("not bounded" in o["rough"] for o in rough)
assert all("rough" not in o and "roughness" not in o for o in plain)
PY

# 5. A rough disc's map (--cpu, the surface integral) loses energy and never gains it: its total
# below the perfect one's and within 6 % of it over this extent (measured 3.5 %: the
# single-scattering loss G2 at alpha = 0.1 is ~0.5 %, the rest the GGX tails past the extent),
# and it lights more pixels than the perfect patch.
s d0 '{"light": {"position": [0.3, 1.2, 0.1]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]}'
s d1 '{"light": {"position": [0.3, 1.2, 0.1]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "roughness": 0.1}]}'
"$SREFL" floor "$DIR/d0.json" -o "$DIR/d0.pfm" --extent -4 -4 4 4 --size 12 12 --cpu || fail "floor d0"
"$SREFL" floor "$DIR/d1.json" -o "$DIR/d1.pfm" --extent -4 -4 4 4 --size 12 12 --cpu || fail "floor d1"
python3 - "$DIR/d0.pfm" "$DIR/d1.pfm" <<'PY' || fail "the rough disc's map"
import struct, sys, math
def read(p):
    b = open(p, "rb").read()
    parts = b.split(b"\n", 3)
    w, h = map(int, parts[1].split())
    return struct.unpack("<%df" % (w * h), parts[3][: 4 * w * h])
a, b = read(sys.argv[1]), read(sys.argv[2])
assert all(math.isfinite(v) and v >= 0 for v in b)
ta, tb = sum(a), sum(b)
assert 0.94 * ta < tb < ta, (ta, tb)
assert sum(1 for v in b if v > 0) > sum(1 for v in a if v > 0), "the blur reaches past the perfect patch"
PY

# 6. Rough mirrors have no GPU form in this build: the GPU path says so once and gives --cpu's bytes.
"$SREFL" floor "$DIR/d1.json" -o "$DIR/d1_gpu.pfm" --extent -4 -4 4 4 --size 12 12 2>"$DIR/err"
case $? in
    0) grep -q "^srefl: note: rough mirrors are evaluated by the double-precision reference" "$DIR/err" ||
           fail "the GPU path on a rough scene does not say what it does: $(cat "$DIR/err")"
       cmp -s "$DIR/d1.pfm" "$DIR/d1_gpu.pfm" || fail "the GPU path's rough map is not --cpu's" ;;
    3) echo "note: no OpenGL context, the GPU path is not checked" ;;
    *) fail "floor on the GPU path, rough: $(cat "$DIR/err")" ;;
esac

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "rough mirrors at the command line: as expected"
