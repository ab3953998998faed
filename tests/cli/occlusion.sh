#!/usr/bin/env bash
# Objects that block each other at the command line (contract: "Objects that block each other"):
# a non-boolean "occlusion" is exit 2 naming it; on the scenes of tests/scenes/occlusion/ the
# --cpu exact map with occlusion differs from the one without (they block each other), the paper
# map is the same byte for byte (the paper never occludes), and on a scene whose objects cannot
# block each other (apart.json) occlusion on and off give the same bytes. (That "occlusion": false
# is today's additive map bit for bit was checked once against the build before occlusion, by cmp
# of --cpu maps of tests/scenes/multi/three_lights_five_objects.json; tests/unit/test_occlusion.cpp
# checks it point by point against the one-object sums.) The GPU floor map occludes as the
# reference does (rel-L1 <= 1e-4 against --cpu, no "does not occlude" note on stderr), and the
# camera view does too (render with occlusion on and off differ).
set -u
SREFL="$1"
SCENES="$2/scenes/occlusion"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

for bad in 1 '"false"' null '[true]'; do
    sed "s/\"occlusion\": true/\"occlusion\": $bad/" "$SCENES/apart.json" >"$DIR/bad.json"
    "$SREFL" floor "$DIR/bad.json" -o "$DIR/bad.pfm" --cpu >/dev/null 2>"$DIR/err"
    rc=$?
    [ "$rc" -eq 2 ] || fail "occlusion $bad -> exit $rc, expected 2"
    [ "$(cat "$DIR/err")" = "srefl: $DIR/bad.json: occlusion: must be true or false" ] ||
        fail "occlusion $bad -> stderr \"$(cat "$DIR/err")\""
done

with_occlusion() {  # with_occlusion SCENE true|false OUT
    python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['occlusion']=sys.argv[2]=='true'; json.dump(s,open(sys.argv[3],'w'))" "$@"
}
for s in sphere_under_disc_beam two_spheres_lit_from_between disc_partly_behind_sphere polygon_over_cylinder; do
    with_occlusion "$SCENES/$s.json" false "$DIR/off.json"
    for m in exact paper; do
        "$SREFL" floor "$SCENES/$s.json" -o "$DIR/on_$m.pfm" --cpu --size 64 64 --method $m || fail "$s $m on"
        "$SREFL" floor "$DIR/off.json" -o "$DIR/off_$m.pfm" --cpu --size 64 64 --method $m || fail "$s $m off"
    done
    cmp -s "$DIR/on_exact.pfm" "$DIR/off_exact.pfm" && fail "$s: occlusion changes nothing in the exact map"
    cmp -s "$DIR/on_paper.pfm" "$DIR/off_paper.pfm" || fail "$s: occlusion changes the paper map"
    "$SREFL" floor "$SCENES/$s.json" -o "$DIR/gpu.pfm" --size 64 64 --method exact 2>"$DIR/gpu_err"
    rc=$?
    [ "$rc" -eq 3 ] && continue  # no OpenGL context: the GPU half is the GL tests' to skip
    [ "$rc" -eq 0 ] || fail "$s: GPU floor exit $rc"
    [ -s "$DIR/gpu_err" ] && fail "$s: GPU floor wrote to stderr: $(cat "$DIR/gpu_err")"
    l1=$("$SREFL" compare "$DIR/gpu.pfm" "$DIR/on_exact.pfm" | awk '{print $2}')
    python3 -c "import sys; sys.exit(0 if float('$l1') <= 1e-4 else 1)" || fail "$s: GPU vs --cpu rel-L1 $l1 > 1e-4"
done
if "$SREFL" render "$SCENES/../../../scenes/occlusion_disc_behind_sphere.json" -o "$DIR/v_on.png" --size 96 54 \
    --reflection-only 2>/dev/null; then
    with_occlusion "$SCENES/../../../scenes/occlusion_disc_behind_sphere.json" false "$DIR/v_off.json"
    "$SREFL" render "$DIR/v_off.json" -o "$DIR/v_off.png" --size 96 54 --reflection-only || fail "render off"
    cmp -s "$DIR/v_on.png" "$DIR/v_off.png" && fail "render: occlusion changes nothing in the camera view"
fi
with_occlusion "$SCENES/apart.json" false "$DIR/apart_off.json"
"$SREFL" floor "$SCENES/apart.json" -o "$DIR/a_on.pfm" --cpu --size 64 64 --method exact || fail "apart on"
"$SREFL" floor "$DIR/apart_off.json" -o "$DIR/a_off.pfm" --cpu --size 64 64 --method exact || fail "apart off"
cmp -s "$DIR/a_on.pfm" "$DIR/a_off.pfm" || fail "apart.json: objects that cannot block each other change the map"
[ "$failures" -eq 0 ] && echo "occlusion: all checks passed"
exit $((failures > 0))
