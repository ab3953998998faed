#!/usr/bin/env bash
# Colour and Fresnel at the command line (contract: "Colour", "Fresnel"): a colour scene's floor
# is a colour PFM ("PF", 3 floats a pixel) and an RGB PNG, its probe prints three numbers a line,
# compare takes two maps of one kind (two grey, two colour) and refuses a grey against a colour one;
# the bad values of reflectance, color and fresnel are exit 2 naming the field. Channel c of a
# colour map is the grey map of that channel's scene bit for bit (here on the CPU and the GPU;
# the GPU's maps against the reference: tests/gl/test_fresnel_maps.cpp).
set -u
SREFL="$1"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"

s() { printf '%s' "$2" >"$DIR/$1.json"; }  # s NAME JSON
light='"light": {"position": [0.3, 1, 0.2], "intensity": 2, "color": [1, 0.5, 0.25]}'
disc='{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "normal": [0.1, -1, 0], "reflectance": [0.9, 0.6, 0.3], "fresnel": {"ior": [1.5, 1.6, 1.7], "k": [0, 0.1, 2]}}'
ball='{"type": "sphere", "center": [1.2, 1.5, 0], "radius": 0.4, "fresnel": "schlick", "reflectance": 0.5}'
s colour "{$light, \"objects\": [$disc, $ball]}"
# Channel 1 (green) by hand: intensity 2 x 0.5, reflectance 0.6, ior 1.6, k 0.1.
s green '{"light": {"position": [0.3, 1, 0.2], "intensity": 1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "normal": [0.1, -1, 0], "reflectance": 0.6, "fresnel": {"ior": 1.6, "k": 0.1}}, {"type": "sphere", "center": [1.2, 1.5, 0], "radius": 0.4, "fresnel": "schlick", "reflectance": 0.5}]}'

channel_equal() {  # channel_equal COLOUR.pfm C GREY.pfm: plane C of the colour map is the grey map, bit for bit
    python3 - "$@" <<'PY'
import sys
c, k, g = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def read(p):
    b = open(p, "rb").read()
    magic, size, scale, data = b.split(b"\n", 3)
    return magic, data
mc, dc = read(c)
mg, dg = read(g)
assert mc == b"PF" and mg == b"Pf", (mc, mg)
assert len(dc) == 3 * len(dg), (len(dc), len(dg))
plane = b"".join(dc[i + 4 * k:i + 4 * k + 4] for i in range(0, len(dc), 12))
sys.exit(0 if plane == dg else 1)
PY
}

for where in --cpu ""; do
    expect 0 "" "$SREFL" floor "$DIR/colour.json" -o "$DIR/colour.pfm" --size 24 16 $where
    head -c 3 "$DIR/colour.pfm" | grep -q '^PF' || fail "floor $where: a colour scene's PFM is not PF"
    [ "$(stat -c %s "$DIR/colour.pfm")" -eq $((14 + 24 * 16 * 12)) ] || fail "floor $where: not 3 floats a pixel"
    expect 0 "" "$SREFL" floor "$DIR/green.json" -o "$DIR/green.pfm" --size 24 16 $where
    channel_equal "$DIR/colour.pfm" 1 "$DIR/green.pfm" || fail "floor $where: the green plane is not the green scene's map"
    expect 0 "" "$SREFL" floor "$DIR/colour.json" -o "$DIR/colour.png" --size 24 16 $where
    file "$DIR/colour.png" | grep -q "RGB" || fail "floor $where: a colour scene's PNG is not RGB"
    printf '0 0 0 0 1 0\n0.5 0 0 0 1 0\n' >"$DIR/points.txt"
    expect 0 "" "$SREFL" probe "$DIR/colour.json" --points "$DIR/points.txt" $where
    grep -Evq '^[^ ]+ [^ ]+ [^ ]+$' "$DIR/out" && fail "probe $where: a colour line is not three numbers: $(cat "$DIR/out")"
    [ "$(wc -l <"$DIR/out")" -eq 2 ] || fail "probe $where: not a line a point"
    cut -d' ' -f2 "$DIR/out" >"$DIR/green_column"
    expect 0 "" "$SREFL" probe "$DIR/green.json" --points "$DIR/points.txt" $where
    cmp -s "$DIR/out" "$DIR/green_column" || fail "probe $where: the green column is not the green scene's probe"
done
expect 0 "" "$SREFL" compare "$DIR/colour.pfm" "$DIR/colour.pfm"
grep -q '^rel_l1 0.000000e+00 ' "$DIR/out" || fail "compare: a colour map against itself: $(cat "$DIR/out")"
expect 2 "^srefl: .*grey.*colour" "$SREFL" compare "$DIR/colour.pfm" "$DIR/green.pfm"
expect 2 "^srefl: .*grey.*colour" "$SREFL" compare "$DIR/green.pfm" "$DIR/colour.pfm"

# The splat method: colour on both sides (the photon tracer takes Fresnel per photon); the GPU's
# photons take no Fresnel: exit 2 naming the field, not a map without it.
s colour_plain "{$light, \"objects\": [{\"type\": \"circle\", \"center\": [0, 2, 0], \"radius\": 0.5, \"reflectance\": [0.9, 0.6, 0.3]}]}"
expect 0 "" "$SREFL" floor "$DIR/colour_plain.json" -o "$DIR/splat.pfm" --size 8 8 --method splat --samples 10000
head -c 3 "$DIR/splat.pfm" | grep -q '^PF' || fail "floor --method splat: a colour scene's PFM is not PF"
expect 0 "" "$SREFL" floor "$DIR/colour.json" -o "$DIR/splat.pfm" --size 8 8 --method splat --samples 10000 --cpu
expect 2 "^srefl: $DIR/colour.json: objects\[0\]\.fresnel: --method splat" "$SREFL" floor "$DIR/colour.json" -o "$DIR/splat.pfm" --size 8 8 --method splat
# render: an RGB picture whose hue follows the light's colour (red > green > blue on the lit floor).
expect 0 "" "$SREFL" render "$DIR/colour_plain.json" -o "$DIR/view.png" --size 32 24
python3 - "$DIR/view.png" "$(dirname "${BASH_SOURCE[0]}")/../../tools" <<'PY' || fail "render: a colour scene's picture is not red > green > blue"
import sys
sys.path.insert(0, sys.argv[2])
from png_rgb import read_png
rows = read_png(sys.argv[1])[3]
s = [sum(r[3 * x + c] for r in rows[len(rows) // 2:] for x in range(len(r) // 3)) for c in range(3)]
sys.exit(0 if s[0] > s[1] > s[2] else 1)
PY

# Bad values: exit 2, one line naming the field.
bad() {  # bad FIELD_PATTERN OBJECT_OR_LIGHT_JSON...
    local field="$1"
    shift
    printf '%s' "$1" >"$DIR/bad.json"
    expect 2 "^srefl: $DIR/bad.json: $field: " "$SREFL" points "$DIR/bad.json"
}
L='"light": {"position": [0, 1, 0]}'
D='"type": "circle", "center": [0, 2, 0], "radius": 0.5'
bad 'objects\[0\]\.fresnel\.ior' "{$L, \"objects\": [{$D, \"fresnel\": {\"ior\": 0}}]}"
bad 'objects\[0\]\.fresnel\.ior' "{$L, \"objects\": [{$D, \"fresnel\": {\"k\": 1}}]}"
bad 'objects\[0\]\.fresnel' "{$L, \"objects\": [{$D, \"fresnel\": \"glass\"}]}"
bad 'objects\[0\]\.fresnel' "{$L, \"objects\": [{$D, \"fresnel\": 1.5}]}"
bad 'objects\[0\]\.fresnel\.ior' "{$L, \"objects\": [{$D, \"fresnel\": {\"ior\": [1.5, 1.6]}}]}"
bad 'objects\[0\]\.fresnel\.k\[2\]' "{$L, \"objects\": [{$D, \"fresnel\": {\"ior\": 1.5, \"k\": [0, 0, -1]}}]}"
bad 'objects\[0\]\.fresnel\.n' "{$L, \"objects\": [{$D, \"fresnel\": {\"ior\": 1.5, \"n\": 2}}]}"
bad 'objects\[0\]\.reflectance' "{$L, \"objects\": [{$D, \"reflectance\": [1, 1]}]}"
bad 'objects\[0\]\.reflectance\[0\]' "{$L, \"objects\": [{$D, \"reflectance\": [2, 0, 0]}]}"
bad 'objects\[0\]\.reflectance' "{$L, \"objects\": [{\"type\": \"sphere\", \"center\": [0, 2, 0], \"radius\": 0.5, \"reflectance\": \"red\"}]}"
bad 'light\.color' "{\"light\": {\"position\": [0, 1, 0], \"color\": [0, 0, 0]}, \"objects\": [{$D}]}"
bad 'light\.color\[0\]' "{\"light\": {\"position\": [0, 1, 0], \"color\": [-1, 1, 1]}, \"objects\": [{$D}]}"
bad 'lights\[1\]\.color' "{\"lights\": [{\"position\": [0, 1, 0]}, {\"position\": [0, 1, 0], \"color\": 1}], \"objects\": [{$D}]}"
bad 'floor\.albedo\[1\]' "{$L, \"objects\": [{$D}], \"floor\": {\"albedo\": [0.5, 1.5, 0.5]}}"
bad 'objects\[0\]\.fresnel' "{$L, \"objects\": [{\"type\": \"cylinder\", \"center\": [0, 2, 0], \"axis\": [1, 0, 0], \"radius\": 0.3, \"height\": 1, \"fresnel\": \"Schlick\"}]}"
bad 'objects\[0\]\.fresnel\.ior' "{$L, \"objects\": [{\"type\": \"polygon\", \"vertices\": [[0, 2, 0], [1, 2, 0], [0, 2, 1]], \"fresnel\": {\"ior\": -1}}]}"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "colour: all passed"
