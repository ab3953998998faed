#!/usr/bin/env bash
# `srefl view` under Xvfb, without a person: replayed keys move the light (and refuse what would
# put it above the object), switch the object and the method, move the camera; the screenshot's
# reflected patch must sit where the closed form (docs/physics.md "Circle"), projected through the
# camera, puts it. Skipped (77) without xvfb-run.
# Usage: view_xvfb.sh SREFL_BINARY TESTS_DIR
set -euo pipefail
srefl=$1
command -v xvfb-run >/dev/null || { echo "xvfb-run not installed: skipped"; exit 77; }
check="python3 $(dirname "$0")/view_check.py"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
view() { xvfb-run -a -s "-screen 0 1280x720x24" "$srefl" view "$@"; }

cat > "$dir/disc.json" <<'JSON'
{"light": {"position": [0, 1.0, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}],
 "camera": {"position": [0, 7, 5], "target": [0, 0, 0], "fov_deg": 50}}
JSON

# Usage errors come before any window.
for bad in "--keys VQ" "--screenshot $dir/x.ppm" "--keys VV --frames 1" "--frames 0"; do
    set +e; "$srefl" view "$dir/disc.json" $bad 2>/dev/null; code=$?; set -e
    [ "$code" -eq 2 ] || fail "view $bad exited $code, expected 2"
done

# V x4: light x 0 -> 0.4. N x10: y 1.0 -> 1.9, the 10th (y = 2.0, the disc's plane) refused.
# L: a sphere's bottom is at 1.5, so with y = 1.9 the switch is refused. M x7: y -> 1.2. L: now
# accepted. 1: paper; K: back to the disc; 2: exact; R: the reflected term alone.
keys="VVVV NNNNNNNNNN L MMMMMMM L 1 K 2 R"
view "$dir/disc.json" --size 480 270 --keys "$keys" --screenshot "$dir/moved.png" >"$dir/out" 2>"$dir/err" ||
    { cat "$dir/err"; fail "view exited non-zero"; }
cat "$dir/out" "$dir/err"
[ "$(grep -c 'refused' "$dir/err")" -eq 2 ] || fail "expected exactly two refused moves"
grep -q "y < 2.00" "$dir/err" || fail "the light's move into the disc's plane was not refused"
grep -q "y < 1.50" "$dir/err" || fail "the switch to the sphere above the light was not refused"
# h = 2 - 1.2 = 0.8; xs = -d xl/h = -2 (0.4)/0.8 = -1; r1 = r (2d - yl)/h = 0.5 (2.8)/0.8 = 1.75.
grep -q "light (0.40, 1.20, 0.00)  h 0.80  patch (-1.00, 0.00) r 1.75  circle  exact  reflection only" "$dir/out" ||
    fail "the state line is not the expected one"

# The patch in the screenshot against the prediction; tolerances as in render.sh (1 px, 3 %).
compare() {  # PNG SCENE LX LY LZ
    read -r cx cy n <<<"$($check lit "$1")"
    read -r px py area <<<"$($check predict "$2" 480 270 "$3" "$4" "$5")"
    echo "lit centroid ($cx, $cy), $n px; predicted ($px, $py), $area px"
    python3 -c "import sys; sys.exit(not (abs($cx-$px) < 1 and abs($cy-$py) < 1 and abs($n-$area) < 0.03*$area))" ||
        fail "the patch in $1 is not where the closed form puts it"
}
compare "$dir/moved.png" "$dir/disc.json" 0.4 1.2 0
view "$dir/disc.json" --size 480 270 --keys R --screenshot "$dir/start.png" >/dev/null
compare "$dir/start.png" "$dir/disc.json" 0 1 0
read -r x0 _ <<<"$($check lit "$dir/start.png")"
read -r x1 _ <<<"$($check lit "$dir/moved.png")"
python3 -c "import sys; sys.exit(not ($x1 < $x0 - 20))" || fail "the patch did not move left (-x) with the light to +x"

# Camera keys: Y x2 (x + 0.5), A x2 (y - 0.5), S x2 (z + 0.5); the camera keeps its target.
view "$dir/disc.json" --size 480 270 --keys "YY AA SS R" --screenshot "$dir/camera.png" >/dev/null
sed 's/"position": \[0, 7, 5\]/"position": [0.5, 6.5, 5.5]/' "$dir/disc.json" > "$dir/moved_camera.json"
compare "$dir/camera.png" "$dir/moved_camera.json" 0 1 0
# A cone and an open tube's inner face (the trace's cones and faces): the window's frame is the
# picture render draws of the same scene (0 measured; half an 8-bit step of mean difference allowed).
cat > "$dir/cone.json" <<'JSON'
{"light": {"position": [1.5, 1, 0]}, "objects": [{"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8]},
 {"type": "cylinder", "center": [1.6, 1.6, 0.4], "axis": [0.3, 0.2, 1], "radius": 0.3, "height": 0.6, "side": "both"}],
 "occlusion": false, "camera": {"position": [2.8, 1.5, 3.2], "target": [0.3, 1.0, -0.3], "fov_deg": 55}}
JSON
view "$dir/cone.json" --size 160 90 --frames 1 --screenshot "$dir/cone_view.png" >/dev/null || fail "view on a cone exited non-zero"
"$srefl" render "$dir/cone.json" -o "$dir/cone_render.png" --size 160 90 || fail "render on a cone exited non-zero"
d=$($check diff "$dir/cone_view.png" "$dir/cone_render.png")
python3 -c "import sys; sys.exit(not ($d < 0.5))" || fail "view and render differ on a cone (mean |diff| $d)"
read -r _ _ lit <<<"$($check lit "$dir/cone_view.png" 40)"
[ "$lit" -gt 500 ] || fail "the cone's view is dark ($lit pixels lit)"
echo "view: all checks passed"
