#!/usr/bin/env bash
# Regenerates every picture of docs/figures.md (the README's figures) into docs/figures/ with the
# built tool: the paper's Fig. 3 (disc, light below / offset), Fig. 4 (sphere, light below /
# offset, the paper's model beside the exact one), Fig. 5 (the application's view, a screenshot of
# `srefl view` under Xvfb when xvfb-run exists, else the same frame from `srefl render`), and a
# strip of frames with the light moving along x. Usage: tools/figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
srefl=${1:-build}/srefl
out=docs/figures
mkdir -p "$out"
size=(640 360)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Fig. 3: the disc, light straight below and offset; camera view and the floor map from above.
for case in below offset; do
    scene=scenes/paper_fig3_circle_$case.json
    "$srefl" render "$scene" -o "$out/fig3_circle_$case.png" --size "${size[@]}"
    "$srefl" floor "$scene" -o "$out/fig3_circle_$case.floor.png" --extent -4 -4 4 4 --size 256 256
done

# Lights with a size: Fig. 3's offset disc lit by a light of radius 0.15 (rho/D = 0.15): the
# soft patch, its penumbra by the sized closed form on the GPU.
"$srefl" render scenes/sized_light_disc.json -o "$out/sized_light_disc.png" --size "${size[@]}"
"$srefl" floor scenes/sized_light_disc.json -o "$out/sized_light_disc.floor.png" --extent -4 -4 4 4 --size 256 256

# Colour and Fresnel: a gold coin (a colour scene) and a glass plate.
"$srefl" floor scenes/gold_coin.json -o "$out/gold_coin.floor.png" --extent -4 -4 4 4 --size 256 256
"$srefl" floor scenes/glass_plate.json -o "$out/glass_plate.floor.png" --extent -2 -4 6 4 --size 256 256
"$srefl" render scenes/gold_coin.json -o "$out/gold_coin.png" --size "${size[@]}"
"$srefl" render scenes/glass_plate.json -o "$out/glass_plate.png" --size "${size[@]}"

# Fig. 4: the sphere, the paper's tangency-disc model beside the exact reflection.
for case in below offset; do
    scene=scenes/paper_fig4_sphere_$case.json
    for method in paper exact; do
        "$srefl" render "$scene" -o "$out/fig4_sphere_$case.$method.png" --size "${size[@]}" --method $method
        "$srefl" floor "$scene" -o "$out/fig4_sphere_$case.$method.floor.png" --extent -4 -4 4 4 --size 256 256 \
            --method $method
    done
done

# Issue 12: a square mirror plate and a lying can; camera view and the floor map from above.
for case in plate can; do
    "$srefl" render "scenes/$case.json" -o "$out/$case.png" --size "${size[@]}"
    "$srefl" floor "scenes/$case.json" -o "$out/$case.floor.png" --extent -4 -4 4 4 --size 256 256
done

# A ring's caustic (the concave face, docs/physics.md "Concave faces"): the floor map from above.
"$srefl" floor scenes/ring_caustic.json -o "$out/ring_caustic.floor.png" --extent -1.2 -1.2 1.2 1.2 --size 256 256

# Fig. 5: the application's view, reached with the paper's keys: V x3 (light x + 0.3), L (sphere).
if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1280x720x24" "$srefl" view scenes/paper_fig3_circle_below.json \
        --size "${size[@]}" --keys "VVVL" --screenshot "$out/fig5_view.png"
else
    echo "xvfb-run not found: fig5_view.png from srefl render instead of the window"
    sed 's/"position": \[0.0, 1.0, 0.0\]/"position": [0.3, 1.0, 0.0]/; s/"circle"/"sphere"/' \
        scenes/paper_fig3_circle_below.json > "$tmp/fig5.json"
    "$srefl" render "$tmp/fig5.json" -o "$out/fig5_view.png" --size "${size[@]}"
fi

# Shadows of the direct light in render and view: a sphere, a tilted disc, a plate and a lying can
# around a low light; a point light (hard shadows) and the same light with radius 0.15 (soft:
# the closed forms of glsl/lib/*_light_visibility.glsl; the can's shadow stays hard).
"$srefl" render scenes/shadows.json -o "$out/shadows_point.png" --size "${size[@]}"
sed 's/"intensity": 4}/"intensity": 4, "radius": 0.15}/' scenes/shadows.json > "$tmp/shadows_sized.json"
"$srefl" render "$tmp/shadows_sized.json" -o "$out/shadows_sized.png" --size "${size[@]}"

# Objects that block each other (docs/physics.md "Occlusion"): a sphere under a disc, between it
# and the light, shadows part of the disc's reflected light, and the disc part of the sphere's;
# the exact --cpu floor map with occlusion (the default) beside "occlusion": false. (--cpu: the
# GPU floor pass does not occlude yet.)
scene=scenes/occlusion_disc_behind_sphere.json
sed 's/"objects"/"occlusion": false, "objects"/' "$scene" > "$tmp/occlusion_off.json"
"$srefl" floor "$scene" -o "$out/occlusion_on.floor.png" --extent -3 -3 4 3 --size 280 240 --method exact --cpu
"$srefl" floor "$tmp/occlusion_off.json" -o "$out/occlusion_off.floor.png" --extent -3 -3 4 3 --size 280 240 \
    --method exact --cpu

# What the camera sees (docs/physics.md "The camera's view"): a chrome ball showing the lamp (a
# light with a size) and the lit floor; a disc's underside showing the bulb's glare and the floor.
for case in chrome_ball disc_glare; do
    "$srefl" render "docs/figures/$case.json" -o "$out/$case.png" --size "${size[@]}"
done

# The strip: the disc's scene with the light at x = -0.4 ... 0.4; the patch runs the other way,
# xs = -d xl / h (docs/physics.md).
frames=()
for x in -0.4 -0.2 0.0 0.2 0.4; do
    sed "s/\"position\": \[0.0, 1.0, 0.0\]/\"position\": [$x, 1.0, 0.0]/" scenes/paper_fig3_circle_below.json \
        > "$tmp/strip_$x.json"
    "$srefl" render "$tmp/strip_$x.json" -o "$tmp/strip_$x.png" --size 320 180
    frames+=("$tmp/strip_$x.png")
done
python3 - "$out/strip_light_x.png" "${frames[@]}" <<'PY'
import sys
sys.path.insert(0, "tools")
from png_rgb import read_png, write_png
images = [read_png(p) for p in sys.argv[2:]]
h, gap = images[0][1], 4
rows = []
for j in range(h):  # frames side by side, 4 black columns between them
    line = bytearray()
    for k, (w, _, ch, px) in enumerate(images):
        line += px[j] + (bytes(3 * gap) if k + 1 < len(images) else b"")
    rows.append(line)
write_png(sys.argv[1], len(rows[0]) // 3, h, rows)
PY
ls -la "$out"
