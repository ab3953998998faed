#!/usr/bin/env bash
# Cones (docs/usage.md "More mirrors"): bad input, one stderr line naming the field and exit 2;
# then what the commands do with a cone: floor, probe and render on the GPU where nothing may
# block another's light (the double reference where it may, saying so; view refuses that case),
# points gives its geometry, the inside of a cone receives nothing.
#   cones.sh SREFL [TESTS_DIR]
set -u
SREFL="$1"
D="$(mktemp -d)"
trap 'rm -rf "$D"' EXIT
DIR="$D"  # cli_expect.sh's folder
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"
s() { printf '%s' "$2" >"$D/$1.json"; }  # s NAME JSON
cone() {  # cone 'EXTRA FIELDS' -> a scene with one cone (light beside it, outside)
    printf '{"light": {"position": [1.5, 1, 0]}, "objects": [{"type": "cone", "center": [0, 2, 0], %s}]}' "$1"
}
ok='"axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]'

# 1. Bad input: each names its field.
s axis0 "$(cone '"axis": [0, 0, 0], "height": 1, "radii": [0.3, 0.8]')"
row 2 "srefl: $D/axis0.json: objects[0].axis: must not be zero" "$SREFL" points "$D/axis0.json"
s axis2 "$(cone '"axis": [0, 1], "height": 1, "radii": [0.3, 0.8]')"
row 2 "srefl: $D/axis2.json: objects[0].axis: must be an array of 3 numbers" "$SREFL" points "$D/axis2.json"
s noaxis "$(cone '"height": 1, "radii": [0.3, 0.8]')"
row 2 "srefl: $D/noaxis.json: objects[0].axis: missing" "$SREFL" points "$D/noaxis.json"
s neg "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [-0.1, 0.8]')"
row 2 "srefl: $D/neg.json: objects[0].radii[0]: must be >= 0, is -0.1" "$SREFL" points "$D/neg.json"
s neg1 "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [0.3, -2]')"
row 2 "srefl: $D/neg1.json: objects[0].radii[1]: must be >= 0, is -2" "$SREFL" points "$D/neg1.json"
s zero "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [0, 0]')"
row 2 "srefl: $D/zero.json: objects[0].radii: must not both be 0" "$SREFL" points "$D/zero.json"
s one "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [0.5]')"
row 2 "srefl: $D/one.json: objects[0].radii: must be an array of 2 numbers [r0, r1]" "$SREFL" points "$D/one.json"
s three "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [0.5, 0.2, 0.1]')"
row 2 "srefl: $D/three.json: objects[0].radii: must be an array of 2 numbers [r0, r1]" "$SREFL" points "$D/three.json"
s str "$(cone '"axis": [0, 1, 0], "height": 1, "radii": [0.5, "x"]')"
row 2 "srefl: $D/str.json: objects[0].radii[1]: must be a number" "$SREFL" points "$D/str.json"
s num "$(cone '"axis": [0, 1, 0], "height": 1, "radii": 0.5')"
row 2 "srefl: $D/num.json: objects[0].radii: must be an array of 2 numbers [r0, r1]" "$SREFL" points "$D/num.json"
s noradii "$(cone '"axis": [0, 1, 0], "height": 1')"
row 2 "srefl: $D/noradii.json: objects[0].radii: missing" "$SREFL" points "$D/noradii.json"
s radius "$(cone '"axis": [0, 1, 0], "height": 1, "radius": 0.5')"
row 2 "srefl: $D/radius.json: objects[0].radius: unknown key" "$SREFL" points "$D/radius.json"
s h0 "$(cone '"axis": [0, 1, 0], "height": 0, "radii": [0.3, 0.8]')"
row 2 "srefl: $D/h0.json: objects[0].height: must be > 0, is 0" "$SREFL" points "$D/h0.json"
s R2 "$(cone "$ok"', "reflectance": 2')"
row 2 "srefl: $D/R2.json: objects[0].reflectance: must be in [0, 1], is 2" "$SREFL" points "$D/R2.json"
# A light inside the frustum (on the axis, at the middle; and just inside the side at its level).
s inside '{"light": {"position": [0, 2, 0]}, "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]}]}'
row 2 "srefl: $D/inside.json: objects[0]: light.position is inside the cone (distance 0 from the axis <= radius 0.55 there, within its height)" "$SREFL" points "$D/inside.json"
s inside_side '{"lights": [{"position": [3, 1, 0]}, {"position": [0.79, 2.74, 0]}], "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]}]}'
row 2 "srefl: $D/inside_side.json: objects[0]: lights[1].position is inside the cone (distance 0.79 from the axis <= radius 0.796667 there, within its height)" "$SREFL" points "$D/inside_side.json"
# Just outside the side there, and beyond the narrow end within the radius: valid.
s outside_side '{"light": {"position": [0.8, 2.74, 0]}, "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]}]}'
row 0 "" "$SREFL" points "$D/outside_side.json"
s beyond '{"light": {"position": [0, 0.2, 0]}, "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]}]}'
row 0 "" "$SREFL" points "$D/beyond.json"
# A light sphere that meets the side.
s meets '{"light": {"position": [1.5, 2, 0], "radius": 1.0}, "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]}]}'
row 2 "srefl: $D/meets.json: light.radius: the light sphere meets objects[0] (radius 1 > distance 0.901249)" "$SREFL" points "$D/meets.json"

# 2. The commands. render draws a cone on the GPU, its picture as the double reference's (--cpu);
# floor on the GPU agrees with --cpu.
s good "$(cone "$ok")"
row 0 "" "$SREFL" render "$D/good.json" -o "$D/r.png" --size 8 8
row 0 "" "$SREFL" render "$D/good.json" -o "$D/r.pfm" --size 24 16 --rays 2
row 0 "" "$SREFL" render "$D/good.json" -o "$D/r_cpu.pfm" --size 24 16 --rays 2 --cpu
# A colour PFM, finite and not black.
pfm_ok() {
    python3 - "$1" <<'PY'
import struct, sys, math
data = open(sys.argv[1], "rb").read()
head = data.split(b"\n", 3)
assert head[0] == b"PF", head[0]
w, h = map(int, head[1].split())
v = struct.unpack("<%df" % (3 * w * h), head[3][: 12 * w * h])
assert all(math.isfinite(x) for x in v), "a NaN or Inf"
assert max(v) > 0, "black"
PY
}
pfm_ok "$D/r.pfm" || fail "render on a cone: the PFM"
# float32 against double, the same rays: 3.1e-6 rel-L1 measured (as CameraView_GL.ConesMatchTheReference); 1e-4 is room.
"$SREFL" compare "$D/r.pfm" "$D/r_cpu.pfm" | awk '{ exit !($2 < 1e-4) }' || fail "cone: GPU render vs --cpu: $("$SREFL" compare "$D/r.pfm" "$D/r_cpu.pfm")"
row 0 "" "$SREFL" floor "$D/good.json" -o "$D/gpu.pfm" --size 24 24
row 0 "" "$SREFL" floor "$D/good.json" -o "$D/cpu.pfm" --size 24 24 --cpu
# float32 against double: 1.3e-7 measured on whole maps (docs/physics.md "Cones"); 1e-5 is room.
"$SREFL" compare "$D/gpu.pfm" "$D/cpu.pfm" | awk '{ exit !($2 < 1e-5) }' || fail "cone: GPU floor vs --cpu: $("$SREFL" compare "$D/gpu.pfm" "$D/cpu.pfm")"
# With a disc that may block it: the double reference, said once.
s two "{\"light\": {\"position\": [1.5, 1, 0]}, \"objects\": [{\"type\": \"cone\", \"center\": [0, 2, 0], $ok}, {\"type\": \"circle\", \"center\": [1, 0.5, 0], \"radius\": 0.2}]}"
row 0 "srefl: floor: note: the GPU passes do not occlude with cones yet: the double reference (--cpu) computes this scene" "$SREFL" floor "$D/two.json" -o "$D/two.pfm" --size 8 8
# render too; view, which has no reference to fall back on, refuses it (before any window).
row 0 "srefl: render: note: the GPU passes do not occlude with cones yet: the double reference (--cpu) computes this scene" "$SREFL" render "$D/two.json" -o "$D/two_view.pfm" --size 12 8 --rays 2
pfm_ok "$D/two_view.pfm" || fail "render on a cone beside a disc: the PFM"
row 2 "srefl: render --reflection-only: not on a scene the double reference draws" "$SREFL" render "$D/two.json" -o "$D/two_r.png" --size 8 8 --reflection-only
if "$SREFL" view 2>&1 | grep -q "no window support"; then
    echo "cones: view not built (no GLFW): its refusal not checked"
else
    row 2 "srefl: $D/two.json: objects[0]: the window's GPU passes do not occlude with cones yet in this build (srefl render draws this scene with the double reference)" "$SREFL" view "$D/two.json" --frames 1
fi
# A cone with Fresnel: the GPU takes its factor at the reflection point (floor/fresnel_cone.glsl).
# float32 against double on the glass cone: the factor's own rounding on top of the cone's 1.3e-7;
# 1e-5 as the other kinds' Fresnel maps (FresnelMaps_GL). Leaving the factor out gives rel-L1 24.
s glass "{\"light\": {\"position\": [1.5, 1, 0]}, \"objects\": [{\"type\": \"cone\", \"center\": [0, 2, 0], $ok, \"fresnel\": {\"ior\": 1.5}}]}"
row 0 "" "$SREFL" floor "$D/glass.json" -o "$D/glass.pfm" --size 24 24
row 0 "" "$SREFL" floor "$D/glass.json" -o "$D/glass_cpu.pfm" --size 24 24 --cpu
"$SREFL" compare "$D/glass.pfm" "$D/glass_cpu.pfm" | awk '{ exit !($2 < 1e-5) }' || fail "a glass cone: GPU floor vs --cpu: $("$SREFL" compare "$D/glass.pfm" "$D/glass_cpu.pfm")"
# points: the cone's geometry.
"$SREFL" points "$D/good.json" >"$D/points.json" || fail "points on a cone"
python3 - "$D/points.json" <<'PY' || fail "points: the cone's entry"
import json, sys
o = json.load(open(sys.argv[1]))[0]
assert o["type"] == "cone" and o["radii"] == [0.3, 0.8] and o["reflects"], o
assert abs(o["half_angle_deg"] - 18.434948822922) < 1e-9, o
PY
# probe: inside the frustum 0, outside the GPU's equals --cpu's.
printf '0 2 0 1 0 0\n3 0 0.4 0 1 0\n' >"$D/pts.txt"
"$SREFL" probe "$D/good.json" --points "$D/pts.txt" >"$D/probe_gpu.txt" || fail "probe on a cone"
"$SREFL" probe "$D/good.json" --points "$D/pts.txt" --cpu >"$D/probe_cpu.txt" || fail "probe --cpu on a cone"
python3 - "$D/probe_gpu.txt" "$D/probe_cpu.txt" <<'PY' || fail "probe: $(paste "$D/probe_gpu.txt" "$D/probe_cpu.txt" | tr '\n' ' ')"
import sys
g = [float(x) for x in open(sys.argv[1])]
c = [float(x) for x in open(sys.argv[2])]
assert g[0] == 0.0 and c[0] == 0.0, (g, c)
assert c[1] > 0 and abs(g[1] - c[1]) <= 1e-5 * c[1], (g, c)
PY

# 3. The inner face ("side", as a cylinder's; docs/physics.md "Concave faces"). Bad sides name the field.
s side_top "$(cone "$ok"', "side": "top"')"
row 2 "srefl: $D/side_top.json: objects[0].side: must be \"outer\", \"inner\" or \"both\"" "$SREFL" points "$D/side_top.json"
s side_num "$(cone "$ok"', "side": 1')"
row 2 "srefl: $D/side_num.json: objects[0].side: must be \"outer\", \"inner\" or \"both\"" "$SREFL" points "$D/side_num.json"
# A lamp shade with the bulb inside: valid with "inner" and "both", exit 2 with "outer" (above).
shade='"type": "cone", "center": [0, 1.2, 0], "axis": [0, 1, 0], "height": 0.6, "radii": [0.55, 0.25]'
for side in inner both; do
    s "shade_$side" "{\"light\": {\"position\": [0.15, 1.15, 0.08]}, \"objects\": [{$shade, \"side\": \"$side\"}]}"
    row 0 "" "$SREFL" points "$D/shade_$side.json"
done
s shade_outer "{\"light\": {\"position\": [0.15, 1.15, 0.08]}, \"objects\": [{$shade, \"side\": \"outer\"}]}"
row 2 "srefl: $D/shade_outer.json: objects[0]: light.position is inside the cone (distance 0.17 from the axis <= radius 0.425 there, within its height)" "$SREFL" points "$D/shade_outer.json"
# No GPU pass draws a cone's inner face yet: floor, probe and render take the double reference,
# said once; the map is --cpu's bit for bit; view refuses.
note="note: the GPU passes draw no cone's inner face yet: the double reference (--cpu) computes this scene"
row 0 "srefl: floor: $note" "$SREFL" floor "$D/shade_inner.json" -o "$D/shade.pfm" --extent -1 -1 1 1 --size 8 8
row 0 "" "$SREFL" floor "$D/shade_inner.json" -o "$D/shade_cpu.pfm" --extent -1 -1 1 1 --size 8 8 --cpu
cmp -s "$D/shade.pfm" "$D/shade_cpu.pfm" || fail "a cone with an inner face: floor is not --cpu's map"
python3 - "$D/shade.pfm" <<'PY' || fail "the shade's map: dark or not finite"
import struct, sys, math
data = open(sys.argv[1], "rb").read()
head = data.split(b"\n", 3)
w, h = map(int, head[1].split())
v = struct.unpack("<%df" % (w * h), head[3][: 4 * w * h])
assert all(math.isfinite(x) for x in v) and max(v) > 0, v
PY
# probe: a point inside the shade is lit (its "0 inside" is the outer face's only).
printf '0 1.0 0 0 1 0\n0.3 0 0.1 0 1 0\n' >"$D/shade_pts.txt"
row 0 "srefl: probe: $note" "$SREFL" probe "$D/shade_inner.json" --points "$D/shade_pts.txt"
awk 'NR == 1 { exit !($1 > 0) }' "$D/out" || fail "probe inside an inner cone: $(cat "$D/out")"
row 0 "srefl: render: $note" "$SREFL" render "$D/shade_inner.json" -o "$D/shade_r.pfm" --size 12 8 --rays 2
pfm_ok "$D/shade_r.pfm" || fail "render on a lamp shade: the PFM"
if "$SREFL" view 2>&1 | grep -q "no window support"; then
    echo "cones: view not built (no GLFW): its refusal of an inner face not checked"
else
    row 2 "srefl: $D/shade_inner.json: objects[0]: the window's GPU passes draw no cone's inner face yet in this build (srefl render draws this scene with the double reference)" "$SREFL" view "$D/shade_inner.json" --frames 1
fi
"$SREFL" points "$D/shade_both.json" | grep -q '"side": "both"' || fail "points does not give the cone's side"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "cones: all checks passed"
