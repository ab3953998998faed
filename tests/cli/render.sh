#!/usr/bin/env bash
# `srefl render` end to end: usage errors, the picture's size, and the reflected patch where the
# closed form (docs/physics.md, "Circle") projected through the camera puts it.
# Usage: render.sh SREFL_BINARY TESTS_DIR
set -euo pipefail
srefl=$1
check="python3 $(dirname "$0")/view_check.py"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cat > "$dir/disc.json" <<'JSON'
{"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
 "camera": {"position": [1, 7, 6], "target": [0, 0, 0], "fov_deg": 50}}
JSON

expect_exit() {  # CODE ARGS...: the command exits with CODE and says one line on stderr
    local code=$1; shift
    set +e; "$srefl" "$@" 2>"$dir/err" >/dev/null; local got=$?; set -e
    [ "$got" -eq "$code" ] || fail "srefl $* exited $got, expected $code: $(cat "$dir/err")"
    [ "$(wc -l < "$dir/err")" -ge 1 ] || fail "srefl $* said nothing on stderr"
}
expect_exit 2 render "$dir/disc.json"
expect_exit 2 render "$dir/disc.json" -o "$dir/x.tiff"  # .png or .pfm only
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --size 0 10
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --method fast
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --exposure -1
expect_exit 2 render "$dir/missing.json" -o "$dir/x.png"
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --samples 0
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --method exact --samples 257  # shading samples: at most 256
expect_exit 2 render "$dir/disc.json" -o "$dir/x.png" --method paper --samples x
SREFL_DISABLE_EGL=1 expect_exit 3 render "$dir/disc.json" -o "$dir/x.png"

# --samples with --method splat: accepted, and the note says it is not used.
"$srefl" render "$dir/disc.json" -o "$dir/splat.png" --size 32 18 --method splat --samples 100 2>"$dir/err" ||
    fail "render --method splat --samples: $(cat "$dir/err")"
grep -q "samples is not used" "$dir/err" || fail "render --method splat --samples: no note on stderr"

# --samples N under exact and paper: N shading samples of the floor a pixel. Far from the patch's
# edge they change nothing; across it they are a finer mean, so a reflected-only picture with 64
# samples and with 1 (filtered) differ only at the edge, by little, and the unfiltered staircase
# (--no-edge-filter, 1 sample) differs from the 64-sample picture by more.
for method in exact paper; do
    "$srefl" render "$dir/disc.json" -o "$dir/s64.png" --size 240 135 --reflection-only --method $method --samples 64 ||
        fail "render --method $method --samples 64"
    "$srefl" render "$dir/disc.json" -o "$dir/s1.png" --size 240 135 --reflection-only --method $method
    "$srefl" render "$dir/disc.json" -o "$dir/stair.png" --size 240 135 --reflection-only --method $method --no-edge-filter
    read -r filtered stair <<<"$($check diff "$dir/s64.png" "$dir/s1.png") $($check diff "$dir/s64.png" "$dir/stair.png")"
    echo "$method: mean |64 samples - 1 filtered| $filtered, |64 samples - unfiltered| $stair (per pixel, 0..255)"
    python3 -c "import sys; sys.exit(not (0 < $filtered < 0.6 * $stair))" ||
        fail "$method: 64 samples must be closer to the filtered picture than to the staircase"
done

# Default size, the full picture.
"$srefl" render "$dir/disc.json" -o "$dir/full.png" 2>"$dir/err" || { cat "$dir/err"; exit 1; }
[ "$($check size "$dir/full.png")" = "960 540" ] || fail "default size is not 960x540"

# The reflected term alone: its lit pixels' centroid and count against the projected closed form.
# Tolerances: the prediction is the exact area centroid of the projected circle; the picture's
# mask counts every pixel the filtered edge touches (its blur reaches ~0.6 px beyond the edge,
# docs/physics.md "Filtered edges"), which widens the ellipse by about half a pixel all round
# (measured: 5871 px against 5727, 2.5 %; symmetric, so the centroid moves by far less): 1 px on the centroid and 3 % on the
# area (perimeter ~ 300 px of a 5700 px ellipse) are several times what that can explain, and a
# patch misplaced by one floor-pixel-sized error in h or xs fails them.
for method in exact paper; do
    "$srefl" render "$dir/disc.json" -o "$dir/patch.png" --size 480 270 --reflection-only --method $method
    read -r cx cy n <<<"$($check lit "$dir/patch.png")"
    read -r px py area <<<"$($check predict "$dir/disc.json" 480 270)"
    echo "$method: lit centroid ($cx, $cy), $n px; predicted ($px, $py), $area px"
    python3 -c "import sys; sys.exit(not (abs($cx-$px) < 1 and abs($cy-$py) < 1 and abs($n-$area) < 0.03*$area))" ||
        fail "$method: the patch is not where the closed form puts it"
done

# The full picture adds the reflection to the direct light: at the patch's projected centroid
# it is brighter than the same scene with a non-reflecting disc.
sed 's/"radius": 0.5/"radius": 0.5, "reflectance": 0/' "$dir/disc.json" > "$dir/dull.json"
"$srefl" render "$dir/disc.json" -o "$dir/lit.png" --size 480 270
"$srefl" render "$dir/dull.json" -o "$dir/dull.png" --size 480 270
x=${px%.*}; y=${py%.*}
read -r r1 _ <<<"$($check pixel "$dir/lit.png" "$x" "$y")"
read -r r0 _ <<<"$($check pixel "$dir/dull.png" "$x" "$y")"
echo "at the patch's centre: $r1 with the mirror, $r0 without"
[ "$r1" -gt $((r0 + 10)) ] || fail "the reflection does not brighten the floor"

# Splat falls back to the exact floor, with a note; the other objects and targets still draw.
"$srefl" render "$dir/disc.json" -o "$dir/splat.png" --size 64 36 --method splat 2>"$dir/err"
grep -q "note" "$dir/err" || fail "no note for --method splat"
echo "render: all checks passed"
