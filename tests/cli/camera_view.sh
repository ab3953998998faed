#!/usr/bin/env bash
# `srefl render` and the camera's view (contract "What the camera sees"), end to end:
#  - bad input exits 2 with one line naming the field: an `environment` that is not three finite
#    numbers >= 0, a camera whose target is its position;
#  - `-o OUT.pfm` writes a colour PFM ("PF", W x H, little endian) of linear radiance, GPU and
#    --cpu alike: a scene of no object shows the environment's radiance where the camera looks
#    above the horizon, exactly (no tone mapping on the way); a point light has no image; a light
#    with a size shows Le = I/(pi rho^2) at the center of its image;
#  - a camera looking straight down takes +x as its right: a sphere light at +x is in the right half.
# Usage: camera_view.sh SREFL_BINARY [TESTS_DIR]
set -euo pipefail
srefl=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect_line() {  # CODE LINE ARGS...: exit CODE, stderr exactly LINE
    local code=$1 line=$2; shift 2
    set +e; "$srefl" "$@" 2>"$dir/err" >/dev/null; local got=$?; set -e
    [ "$got" -eq "$code" ] || fail "srefl $* exited $got, expected $code: $(cat "$dir/err")"
    [ "$(cat "$dir/err")" = "$line" ] || fail "srefl $*: stderr \"$(cat "$dir/err")\", expected \"$line\""
}
scene() { printf '%s' "$2" > "$dir/$1.json"; }
light='"light": {"position": [0, 1, 0]}, "objects": []'
for bad in '[1, 2]' '"grey"' '[0, -1, 0]' '[0, 0, 1e999]' '[1, 2, 3, 4]' '[0, null, 0]'; do
    scene env "{$light, \"environment\": $bad}"
    set +e; "$srefl" render "$dir/env.json" -o "$dir/x.pfm" 2>"$dir/err"; rc=$?; set -e
    [ "$rc" -eq 2 ] || fail "environment $bad: exit $rc"
    [ "$(wc -l < "$dir/err")" -eq 1 ] || fail "environment $bad: not one line: $(cat "$dir/err")"
    grep -q "^srefl: $dir/env.json: environment" "$dir/err" || fail "environment $bad: $(cat "$dir/err")"
done
scene env "{$light, \"environment\": [0, -1, 0]}"
expect_line 2 "srefl: $dir/env.json: environment[1]: must be >= 0" render "$dir/env.json" -o "$dir/x.pfm"
scene cam "{$light, \"camera\": {\"position\": [1, 2, 3], \"target\": [1, 2, 3]}}"
expect_line 2 "srefl: $dir/cam.json: camera.target: must differ from camera.position" render "$dir/cam.json" -o "$dir/x.png"
scene ok "{$light}"
for rays in 0 17 x; do
    set +e; "$srefl" render "$dir/ok.json" -o "$dir/x.pfm" --rays $rays 2>"$dir/err"; rc=$?; set -e
    [ "$rc" -eq 2 ] && grep -q -- "--rays" "$dir/err" || fail "--rays $rays: exit $rc, $(cat "$dir/err")"
done
set +e; "$srefl" render "$dir/ok.json" -o "$dir/x.pfm" --cpu --reflection-only 2>/dev/null; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "--cpu --reflection-only: exit $rc"

# The environment above the horizon, a point light unseen, a sphere light's radiance.
scene sky '{"lights": [{"position": [0, 1, -3]}, {"position": [0.5, 2, -6], "intensity": 2, "radius": 0.3}],
  "objects": [], "environment": [0.25, 0.5, 1.0],
  "camera": {"position": [0, 2, 0], "target": [0, 2, -1], "fov_deg": 60}}'
for cpu in "" "--cpu"; do
    "$srefl" render "$dir/sky.json" -o "$dir/sky.pfm" --size 32 24 --rays 2 $cpu || fail "render sky $cpu"
    python3 - "$dir/sky.pfm" "$cpu" <<'PY' || fail "sky picture ${cpu:-gpu}"
import math, struct, sys
data = open(sys.argv[1], "rb").read()
parts = data.split(b"\n", 3)
assert parts[0] == b"PF", parts[0]
w, h = map(int, parts[1].split())
assert (w, h) == (32, 24), (w, h)
assert float(parts[2]) < 0
px = struct.unpack("<%df" % (w * h * 3), parts[3])
def at(i, j):  # row j from the top
    k = ((h - 1 - j) * w + i) * 3
    return px[k:k + 3]
top = at(2, 1)  # looking up and to the left: the sky, nothing else
assert all(abs(a - b) <= 1e-6 * b for a, b in zip(top, (0.25, 0.5, 1.0))), top
# The sphere light, 6 away along -z, 0.5 right, 0 up... (0.5, 0) in the view plane at distance 6:
# x = 0.5/6 / tan(30 deg) / (32/24) of the half-width right of the center, on the middle row.
Le = 2.0 / (math.pi * 0.3 ** 2)
x = 16 + 16 * (0.5 / 6) / math.tan(math.radians(30)) / (32 / 24)
c = at(int(x), 12)
assert all(abs(v - Le) <= 1e-4 * Le for v in c), (c, Le)
# No image of the point light (0, 1, -3): below the center by 1/3 / tan(30) of the half-height.
y = 12 + 12 * (1 / 3) / math.tan(math.radians(30))
p = at(16, int(y))
assert p[0] < 10.0, p   # the floor's radiance there, nowhere near a light's
print("sky %s: environment %s, light sphere %.4g (Le %.4g)" % (sys.argv[2] or "gpu", top, c[0], Le))
PY
done

# Straight down: +x is the right. A light sphere at x = +1 appears right of the center.
scene down '{"light": {"position": [1, 1, 0], "radius": 0.2}, "objects": [],
  "camera": {"position": [0, 5, 0], "target": [0, 0, 0], "fov_deg": 60}}'
for cpu in "" "--cpu"; do
    "$srefl" render "$dir/down.json" -o "$dir/down.pfm" --size 20 20 --rays 2 $cpu || fail "render down $cpu"
    python3 - "$dir/down.pfm" <<'PY' || fail "straight down ${cpu:-gpu}: +x is not the right"
import struct, sys
data = open(sys.argv[1], "rb").read()
parts = data.split(b"\n", 3)
w, h = map(int, parts[1].split())
px = struct.unpack("<%df" % (w * h * 3), parts[3])
best = max(range(w * h), key=lambda k: px[3 * k])
i = best % w
assert i >= w // 2, i
PY
done
echo "camera_view: all checks passed"
