#!/usr/bin/env bash
# The catalog of bad and extreme inputs (issue 16): per row the input, the exit code and the one
# stderr line expected, exactly. Then what a row cannot say: outputs are replaced atomically
# (a write that fails or is killed leaves the old file), `points` prints no patch where nothing
# is drawn, the GPU and --cpu agree at the edge of validity.
#   bad_input.sh SREFL [TESTS_DIR]
set -u
SREFL="$1"
D="$(mktemp -d)"
trap 'rm -rf "$D"' EXIT
DIR="$D"  # cli_expect.sh's folder
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"

s() { printf '%s' "$2" >"$D/$1.json"; }  # s NAME JSON
disc='{"type": "circle", "center": [0, 2, 0], "radius": 0.5}'
s valid "{\"light\": {\"position\": [0.2, 1, 0]}, \"objects\": [$disc]}"
pfm() {  # pfm FILE W H V...: a little-endian grey PFM holding the values V
    python3 - "$@" <<'PY'
import struct, sys
f, w, h, *v = sys.argv[1:]
open(f, "wb").write(b"Pf\n%s %s\n-1.0\n" % (w.encode(), h.encode()) + struct.pack("<%df" % len(v), *map(float, v)))
PY
}

# 1. Writes that fail say so (and exit 1): a full device behind the output's name, a full stdout,
# a file size limit (EFBIG).
ln -s /dev/full "$D/full.png"
ln -s /dev/full "$D/full.pfm"
ln -s /dev/full "$D/full.md"
row 1 "srefl: $D/full.png: cannot write: No space left on device" "$SREFL" floor "$D/valid.json" -o "$D/full.png" --size 8 8 --cpu
row 1 "srefl: $D/full.pfm: cannot write: No space left on device" "$SREFL" floor "$D/valid.json" -o "$D/full.pfm" --size 8 8 --cpu
row 1 "srefl: stdout: cannot write: No space left on device" sh -c "'$SREFL' points '$D/valid.json' >/dev/full"
row 1 "srefl: stdout: cannot write: No space left on device" sh -c "'$SREFL' shader '$D/valid.json' >/dev/full"
row 1 "srefl: stdout: cannot write: No space left on device" sh -c "'$SREFL' --help >/dev/full"
pfm "$D/a.pfm" 2 1 1 2
row 1 "srefl: stdout: cannot write: No space left on device" sh -c "'$SREFL' compare '$D/a.pfm' '$D/a.pfm' >/dev/full"
printf 'old' >"$D/old.pfm"
row 1 "srefl: $D/old.pfm: cannot write: File too large" bash -c "trap '' XFSZ; ulimit -f 4; exec '$SREFL' floor '$D/valid.json' -o '$D/old.pfm' --size 64 64 --cpu"
[ "$(cat "$D/old.pfm")" = old ] || fail "a failed write destroyed the old file"
# Without the caller's trap: srefl ignores SIGXFSZ itself, so the write fails (EFBIG), the
# temporary file is removed and the exit says why (it used to be killed, leaving .old.pfm.srefl-*).
row 1 "srefl: $D/old.pfm: cannot write: File too large" bash -c "ulimit -f 4; exec '$SREFL' floor '$D/valid.json' -o '$D/old.pfm' --size 64 64 --cpu"
[ "$(cat "$D/old.pfm")" = old ] || fail "a write past the file size limit destroyed the old file"
ls -A "$D" | grep -q 'srefl-' && fail "a write past the file size limit left a temporary file: $(ls -A "$D" | grep 'srefl-')"

# 2. Fail before the work: the output is checked before rendering (a 16384^2 --cpu map would take
# minutes; the timeout of row() catches a check made after it).
mkdir "$D/folder"
row 2 "srefl: floor -o: $D/none/m.pfm: no folder $D/none" "$SREFL" floor "$D/valid.json" -o "$D/none/m.pfm" --size 16384 16384 --cpu
row 2 "srefl: floor -o: $D/folder.pfm: is a folder" bash -c "mkdir '$D/folder.pfm' && exec '$SREFL' floor '$D/valid.json' -o '$D/folder.pfm' --size 16384 16384 --cpu"
row 2 "srefl: render -o: /sys/srefl.png: cannot write in /sys: Permission denied" "$SREFL" render "$D/valid.json" -o /sys/srefl.png
row 2 "srefl: stability --out: $D/none/s.md: no folder $D/none" "$SREFL" stability --cpu --out "$D/none/s.md"

# 3. Valid input never ends in "internal error": the ranges srefl supports, at load.
s intensity '{"light": {"position": [0, 1, 0], "intensity": 1e308}, "objects": []}'
row 2 "srefl: $D/intensity.json: light.intensity: must be in [0, 1e+12], is 1e+308" "$SREFL" floor "$D/intensity.json" -o "$D/m.pfm" --size 8 8 --cpu
s center "{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [$disc, {\"type\": \"sphere\", \"center\": [1e308, 2, 0], \"radius\": 1}]}"
row 2 "srefl: $D/center.json: objects[1].center[0]: must be in [-1e+07, 1e+07], is 1e+308" "$SREFL" points "$D/center.json"
s radius '{"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1e300}]}'
row 2 "srefl: $D/radius.json: objects[0].radius: must be <= 1e+07, is 1e+300" "$SREFL" points "$D/radius.json"
python3 -c "import json; print(json.dumps({'light': {'position': [0, 1, 0]}, 'objects': [{'type': 'sphere', 'center': [0, 3, 0], 'radius': 0.1}] * 100000}))" >"$D/objects.json"
row 2 "srefl: $D/objects.json: objects: at most 512 objects of a kind, has 100000 of type \"sphere\"" "$SREFL" floor "$D/objects.json" -o "$D/m.pfm" --size 8 8
python3 -c "import json; print(json.dumps({'lights': [{'position': [0, 1, 0]}] * 100000, 'objects': []}))" >"$D/lights.json"
row 2 "srefl: $D/lights.json: lights: at most 1024 lights, has 100000" "$SREFL" floor "$D/lights.json" -o "$D/m.pfm" --size 8 8
s low_disc '{"light": {"position": [0, 1e-31, 0], "intensity": 1e12}, "objects": [{"type": "circle", "center": [0, 1e-30, 0], "radius": 1}]}'
row 2 "srefl: $D/low_disc.json: objects[0]: the reflection of light peaks at 2.77008e+71 W/m2 (R I / h'^2, h' = 1.9e-30 the virtual light's height), past the 1e+30 srefl supports" "$SREFL" floor "$D/low_disc.json" -o "$D/m.pfm" --size 8 8 --cpu
# Every kind's peak bound (scene.cpp peak_irradiance): convex mirrors by the path's length,
# polygons by the virtual light's height, a light with a size from its nearest surface point.
s low_sphere '{"light": {"position": [1e-6, 1e-20, 0], "intensity": 1e12}, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]}'
row 2 "srefl: $D/low_sphere.json: objects[0]: the reflection of light peaks at 3.99929e+36 W/m2 (R I / p^2, p = 5.00044e-13 the shortest path from the light by the sphere to the floor), past the 1e+30 srefl supports" "$SREFL" floor "$D/low_sphere.json" -o "$D/m.pfm" --size 8 8 --cpu
s low_cylinder '{"light": {"position": [0, 1e-20, 1e-6], "intensity": 1e12}, "objects": [{"type": "cylinder", "center": [0, 1, 0], "axis": [1, 0, 0], "radius": 1, "height": 2}]}'
row 2 "srefl: $D/low_cylinder.json: objects[0]: the reflection of light peaks at 3.99929e+36 W/m2 (R I / p^2, p = 5.00044e-13 the shortest path from the light by the cylinder to the floor), past the 1e+30 srefl supports" "$SREFL" points "$D/low_cylinder.json"
s low_polygon '{"light": {"position": [0.1, 5e-16, 0.1], "intensity": 10}, "objects": [{"type": "polygon", "vertices": [[-0.5, 1e-15, -0.5], [0.5, 1e-15, -0.5], [0.5, 1e-15, 0.5], [-0.5, 1e-15, 0.5]]}]}'
row 2 "srefl: $D/low_polygon.json: objects[0]: the reflection of light peaks at 4.44444e+30 W/m2 (R I / h'^2, h' = 1.5e-15 the virtual light's height), past the 1e+30 srefl supports" "$SREFL" points "$D/low_polygon.json"
s low_sized_disc '{"light": {"position": [0.1, 1e-15, 0], "radius": 5e-16, "intensity": 100}, "objects": [{"type": "circle", "center": [0, 2e-15, 0], "radius": 0.5}]}'
row 2 "srefl: $D/low_sized_disc.json: objects[0]: the reflection of light peaks at 1.11111e+31 W/m2 (R I / h'^2, h' = 3e-15 the virtual light's height), past the 1e+30 srefl supports" "$SREFL" points "$D/low_sized_disc.json"
s low_sized_sphere '{"light": {"position": [2e-6, 1e-12, 0], "radius": 9e-13, "intensity": 1e5}, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]}'
row 2 "srefl: $D/low_sized_sphere.json: objects[0]: the reflection of light peaks at 1e+31 W/m2 (R I / p^2, p = 1e-13 the shortest path from the light by the sphere to the floor), past the 1e+30 srefl supports" "$SREFL" points "$D/low_sized_sphere.json"
# The same sphere with a point light, and with the default intensity, are within the bound.
s low_point_sphere '{"light": {"position": [2e-6, 1e-12, 0], "intensity": 1e5}, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]}'
"$SREFL" points "$D/low_point_sphere.json" >/dev/null 2>"$D/err" || fail "a sphere scene within the peak bound: $(cat "$D/err")"
s low_sphere_ok '{"light": {"position": [1e-6, 1e-20, 0]}, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]}'
"$SREFL" points "$D/low_sphere_ok.json" >/dev/null 2>"$D/err" || fail "a sphere scene within the peak bound: $(cat "$D/err")"
# The corners of the supported ranges are computed, finite, exit 0.
s corner '{"light": {"position": [1e7, 1e-7, -1e7], "intensity": 1e12}, "objects": [{"type": "sphere", "center": [-1e7, 1e7, 1e7], "radius": 1e7}, {"type": "circle", "center": [1e7, 1e7, 1e7], "radius": 1e7, "normal": [1e-300, -1e300, 0]}]}'
"$SREFL" floor "$D/corner.json" -o "$D/corner.pfm" --extent -1e7 -1e7 1e7 1e7 --size 16 16 --cpu 2>"$D/err" || fail "the ranges' corner: $(cat "$D/err")"
"$SREFL" points "$D/corner.json" | grep -q null && fail "points prints null within the supported ranges"

# 4. Every reader has a limit.
row 2 "srefl: /dev/zero: the file is larger than the limit of 16777216 bytes" "$SREFL" points /dev/zero
# A points file without newlines is refused at its first over-long line (it used to be read until
# memory ran out): from a device, through a pipe, on the GPU path and --cpu alike.
row 2 "srefl: /dev/zero: line 1: longer than 4096 bytes" "$SREFL" probe "$D/valid.json" --points /dev/zero --cpu
row 2 "srefl: /dev/full: line 1: longer than 4096 bytes" "$SREFL" probe "$D/valid.json" --points /dev/full
{ printf '0 0 0 0 1 0\n'; head -c 5000 /dev/zero | tr '\0' 1; } >"$D/long_line.txt"
row 2 "srefl: /dev/stdin: line 2: longer than 4096 bytes" bash -c "cat '$D/long_line.txt' | exec '$SREFL' probe '$D/valid.json' --points /dev/stdin --cpu"
printf 'Pf\n65536 65536\n-1\n' >"$D/huge.pfm"
row 2 "srefl: compare $D/huge.pfm: 65536x65536 is past the limit of 268435456 pixels" "$SREFL" compare "$D/huge.pfm" "$D/a.pfm"
{ printf 'Pf\n16384 16384\n-1.0\n'; head -c 40 /dev/zero; } >"$D/short.pfm"
row 2 "srefl: compare $D/short.pfm: the header says 16384x16384 (1073741844 bytes), the file has 60" "$SREFL" compare "$D/short.pfm" "$D/a.pfm"
python3 -c "print('{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [], \"many\": [' + ', '.join(['1e999'] * 1000000) + ']}')" >"$D/overflow.json"
row 2 "srefl: $D/overflow.json: many: unknown key" "$SREFL" points "$D/overflow.json"   # linear: 1 s, not 48
python3 -c "print('{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [], \"distinct\": [' + ', '.join('%de999' % k for k in range(1, 101)) + ']}')" >"$D/distinct.json"
row 2 "srefl: $D/distinct.json: distinct: unknown key" "$SREFL" points "$D/distinct.json"
s key '{"light": {"position": [0, 1, 0]}, "objects": [], "k1e999": 1}'
row 2 "srefl: $D/key.json: k1e999: unknown key" "$SREFL" points "$D/key.json"
s huge_radius "{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [{\"type\": \"circle\", \"center\": [0, 2, 0], \"radius\": -1e999}]}"
row 2 "srefl: $D/huge_radius.json: objects[0].radius: must be finite" "$SREFL" points "$D/huge_radius.json"

# 5. compare tells the truth: a NaN or Inf in either map is counted, and nothing is measured.
pfm "$D/nan.pfm" 2 1 nan 2
pfm "$D/inf.pfm" 2 1 1 inf
row 2 "srefl: compare not measured: non-finite values (NaN or Inf): 0 of 2 in $D/a.pfm, 1 of 2 in $D/nan.pfm" "$SREFL" compare "$D/a.pfm" "$D/nan.pfm"
row 2 "srefl: compare not measured: non-finite values (NaN or Inf): 1 of 2 in $D/inf.pfm, 1 of 2 in $D/nan.pfm" "$SREFL" compare "$D/inf.pfm" "$D/nan.pfm"
[ -s "$D/out" ] && fail "compare printed a measurement of maps holding NaN: $(cat "$D/out")"

# 6. The stability catalog is input too.
catalog() {  # catalog SIZE_JSON: a one-case catalog of the valid scene
    mkdir -p "$D/cat"
    cp "$D/valid.json" "$D/cat/v.json"
    printf '{"cases": [{"name": "v", "what": "w", "scene": "v.json", "extent": [-1, -1, 1, 1], "size": %s, "bound": 1e-3, "bound_why": "b"}]}' "$1" >"$D/cat/catalog.json"
}
catalog '[0, 0]'
row 2 "srefl: $D/cat/catalog.json: cases[0].size[0]: must be an integer in [1, 2048]" "$SREFL" stability --cpu --catalog "$D/cat"
catalog '[-1, 5]'
row 2 "srefl: $D/cat/catalog.json: cases[0].size[0]: must be an integer in [1, 2048]" "$SREFL" stability --cpu --catalog "$D/cat"
catalog '[100000, 100000]'
row 2 "srefl: $D/cat/catalog.json: cases[0].size[0]: must be an integer in [1, 2048]" "$SREFL" stability --cpu --catalog "$D/cat"
catalog '[4, "4"]'
row 2 "srefl: $D/cat/catalog.json: cases[0].size[1]: must be a finite number" "$SREFL" stability --cpu --catalog "$D/cat"
catalog '[4, 4]'
"$SREFL" stability --cpu --catalog "$D/cat" --out "$D/stability.md" 2>"$D/err" || fail "a valid catalog: $(cat "$D/err")"
grep -q '1 of 1 cases pass' "$D/stability.md" || fail "stability --out wrote no report"

# 7. Messages stay one printable line.
s newline '{"light": {"position": [0, 1, 0]}, "objects": [], "a\nb\u0000c\u001b[2J\u0085": 1}'
row 2 "srefl: $D/newline.json: a\\nb\\0c\\x1B[2J\\xC2\\x85: unknown key" "$SREFL" points "$D/newline.json"
s type '{"light": {"position": [0, 1, 0]}, "objects": [{"type": "cu\nbe"}]}'
row 2 "srefl: $D/type.json: objects[0].type: must be \"circle\", \"sphere\", \"polygon\", \"cylinder\" or \"cone\", not \"cu\\nbe\"" "$SREFL" points "$D/type.json"
# A name of 1 MB is quoted by its first 64 bytes and "...", not as a 1 MB line.
long=$(head -c 1000000 /dev/zero | tr '\0' k)
k64=$(head -c 64 /dev/zero | tr '\0' k)
s long_key "{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [], \"$long\": 1}"
row 2 "srefl: $D/long_key.json: $k64...: unknown key" "$SREFL" points "$D/long_key.json"
s long_type "{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [{\"type\": \"$long\"}]}"
row 2 "srefl: $D/long_type.json: objects[0].type: must be \"circle\", \"sphere\", \"polygon\", \"cylinder\" or \"cone\", not \"$k64...\"" "$SREFL" points "$D/long_type.json"
s long_token "{\"light\": {\"position\": [0, 1, 0]}, \"objects\": [], \"$long"
row 2 "srefl: $D/long_token.json: not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 1000052: syntax error while parsing object key - invalid string: missing closing quote; last read: '\"$(head -c 63 /dev/zero | tr '\0' k)...'; expected string literal" "$SREFL" points "$D/long_token.json"
mkdir -p "$D/longcat"
printf '{"cases": [], "%s": 1}' "$long" >"$D/longcat/catalog.json"
row 2 "srefl: $D/longcat/catalog.json: $k64...: unknown key" "$SREFL" stability --cpu --catalog "$D/longcat"
printf '{"light": {"position": [0, 1, 0]}, "objects": [], "\xff\xfe": 1}' >"$D/utf8.json"
row 2 "srefl: $D/utf8.json: not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 52: syntax error while parsing object key - invalid string: ill-formed UTF-8 byte; last read: '\"\\xFF'; expected string literal" "$SREFL" points "$D/utf8.json"
row 2 "srefl: usage: srefl COMMAND ... (commands: bench, compare, floor, points, probe, render, shader, stability, view; srefl --help for each one's options)" "$SREFL"
row 2 "srefl: unknown command \"\\x1B[2J\" (commands: bench, compare, floor, points, probe, render, shader, stability, view)" "$SREFL" "$(printf '\033[2J')"
row 2 "srefl: render --sphere-table: 8 is out of range [16, 4096]" "$SREFL" render "$D/valid.json" -o "$D/table.png" --sphere-table 8
"$SREFL" --help >"$D/out" 2>&1 && [ "$(wc -l <"$D/out")" -gt 5 ] || fail "--help prints no usage"

# 1 (atomic). A write killed at any moment (SIGXFSZ after 1, 4, 16, 64 KiB of a 256 KiB map, and
# kill -9 at spread-out moments of a run) leaves the old file or the complete new one.
"$SREFL" floor "$D/valid.json" -o "$D/new.pfm" --extent -2 -2 2 2 --size 256 256 --cpu || fail "floor"
printf 'old' >"$D/old"
for blocks in 1 4 16 64; do
    printf 'old' >"$D/kept.pfm"
    { bash -c "ulimit -f $blocks; exec '$SREFL' floor '$D/valid.json' -o '$D/kept.pfm' --extent -2 -2 2 2 --size 256 256 --cpu"; } 2>/dev/null
    cmp -s "$D/kept.pfm" "$D/old" || fail "killed after $blocks KiB of the write: the old file is gone"
    ls -A "$D" | grep -q 'kept.pfm.srefl-' && fail "stopped after $blocks KiB of the write: a temporary file is left"
done
printf 'old' >"$D/killed.pfm"
for delay in 0.05 0.1 0.15 0.2 0.25 0.3 0.4 0.5 0.7 1.0; do
    "$SREFL" floor "$D/valid.json" -o "$D/killed.pfm" --extent -2 -2 2 2 --size 256 256 --cpu &
    pid=$!
    sleep "$delay"
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    cmp -s "$D/killed.pfm" "$D/old" || cmp -s "$D/killed.pfm" "$D/new.pfm" ||
        fail "kill -9 after $delay s left a piece ($(stat -c %s "$D/killed.pfm") bytes)"
done

# 8. points prints no patch for an object that does not reflect, whatever its kind.
s noreflect "{\"light\": {\"position\": [0, -1, 0]}, \"objects\": [$disc, {\"type\": \"sphere\", \"center\": [3, 2, 0], \"radius\": 0.5}]}"
"$SREFL" points "$D/noreflect.json" >"$D/out" || fail "points on lights under the floor"
grep -q '"reflects": true' "$D/out" && fail "a light under the floor reflects"
grep -Eq '"(paper_patch|patch|center|radius|bounded)"' <(python3 -c "
import json, sys
for o in json.load(open('$D/out')): print(' '.join('\"%s\"' % k for k in o))") && fail "points prints a patch that is not drawn: $(head -c 300 "$D/out")"

# 9. One decision at the edge: a light 2^-52 under a disc at y = 2 reflects, for every path.
s edge '{"light": {"position": [0, 1.9999999999999998, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]}'
"$SREFL" points "$D/edge.json" | grep -q '"reflects": true' || fail "points: the light under the disc does not reflect"
"$SREFL" floor "$D/edge.json" -o "$D/edge_cpu.pfm" --extent -4 -4 4 4 --size 16 16 --cpu || fail "floor --cpu on the edge"
"$SREFL" floor "$D/edge.json" -o "$D/edge_gpu.pfm" --extent -4 -4 4 4 --size 16 16 2>"$D/err"
case $? in
    0) read -r _ l1 _ _ _ iou _ < <("$SREFL" compare "$D/edge_gpu.pfm" "$D/edge_cpu.pfm")
       # float32 rounding only: the map is a smooth 1/|F - L'|^2 (bound 1e-3, the catalog's).
       python3 -c "import sys; sys.exit(0 if $l1 < 1e-3 and $iou == 1 else 1)" || fail "GPU and --cpu differ at the edge: rel_l1 $l1 iou $iou" ;;
    3) echo "note: no OpenGL context, the GPU half of class 9 is not checked" ;;
    *) fail "floor on the GPU at the edge: $(cat "$D/err")" ;;
esac

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "bad input: every row as expected"
