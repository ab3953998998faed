#!/usr/bin/env bash
# The floor shader's limits (docs/usage.md "Limits"), per limit: the scene just past it is exit 2
# with one line naming `objects`, in under 2 s (refused before any work: these scenes used to
# end in exit 1 after the work, 341 cylinders x 1024 lights after 211-278 s), and the scene at
# it is drawn (exit 0; probed at one receiver, the cheapest GPU pass). --cpu, the paper method
# and "occlusion": false are not held to the occlusion limits; the floor map counts the objects
# that may block over its extent (floor_command.cpp).
#   limits.sh SREFL [TESTS_DIR]
set -u
SREFL="$1"
D="$(mktemp -d)"
trap 'rm -rf "$D"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
echo "0 0 0  0 1 0" >"$D/p.txt"

# scene NAME LIGHTS SPHERES DISCS CYLINDERS POLYGONS OCCLUSION: small mirrors in grids over a grid
# of lights at y = 0.5, every light under every mirror.
scene() {
    python3 - "$D/$1.json" "${@:2}" <<'PY'
import json, sys
out, L, S, D, C, P, occ = sys.argv[1], *map(int, sys.argv[2:7]), sys.argv[7] == "1"
def spot(i, n, y):
    k = max(1, int(n ** 0.5 + 0.999))
    return [0.5 * (i % k) - 0.25 * k, y, 0.5 * (i // k) - 0.25 * k]
objs = [{"type": "sphere", "center": spot(i, S, 2), "radius": 0.1} for i in range(S)]
objs += [{"type": "circle", "center": spot(i, D, 2.5), "radius": 0.1} for i in range(D)]
objs += [{"type": "cylinder", "center": spot(i, C, 3), "axis": [1, 0, 0], "radius": 0.05, "height": 0.2} for i in range(C)]
for i in range(P):
    x, y, z = spot(i, P, 3.5)
    objs.append({"type": "polygon", "vertices": [[x - .1, y, z - .1], [x + .1, y, z - .1], [x + .1, y, z + .1], [x - .1, y, z + .1]]})
lights = [{"position": [0.01 * (i % 32), 0.5, 0.01 * (i // 32)]} for i in range(L)]
json.dump({"lights": lights, "objects": objs, "occlusion": occ}, open(out, "w"))
PY
}

# past SECONDS 'EXPECTED STDERR LINE' CMD...: exit 2 and that one line, within SECONDS.
past() {
    local seconds="$1" line="$2"
    shift 2
    local t0=$(date +%s%N)
    timeout 60 "$@" >/dev/null 2>"$D/err"
    local rc=$? ms=$((($(date +%s%N) - t0) / 1000000))
    [ "$rc" -eq 2 ] || { fail "$* -> exit $rc, expected 2: $(head -c 300 "$D/err")"; return; }
    [ "$(cat "$D/err")" = "$line" ] || fail "$* -> stderr \"$(cat "$D/err")\", expected \"$line\""
    [ "$ms" -le $((seconds * 1000)) ] || fail "$* -> refused after $ms ms, not before the work"
}
# at CMD...: exit 0.
at() { "$@" >/dev/null 2>"$D/err" || fail "$* -> exit $?: $(head -c 300 "$D/err")"; }

scene at_limit 1 32 0 0 0 1
"$SREFL" probe "$D/at_limit.json" --points "$D/p.txt" >/dev/null 2>&1
[ $? -eq 3 ] && { echo "limits: no OpenGL context: skipped"; exit 77; }

# 1. With occlusion, at most kMaxBlockersPerKind (32) objects of a kind: the masks' bits.
masks=": the floor shader's occlusion masks hold one bit a blocker"
scene spheres33 1 33 0 0 0 1
for cmd in "probe --points $D/p.txt" "render -o $D/r.png --size 16 16"; do
    set -- $cmd
    past 2 "srefl: $D/spheres33.json: objects: with occlusion, at most 32 spheres (has 33)$masks" \
        "$SREFL" "$1" "$D/spheres33.json" "${@:2}"
done
"$SREFL" view "$D/spheres33.json" --frames 1 >/dev/null 2>"$D/err"
grep -q "no window support" "$D/err" ||
    past 2 "srefl: $D/spheres33.json: objects: with occlusion, at most 32 spheres (has 33)$masks" \
        "$SREFL" view "$D/spheres33.json" --frames 1
at "$SREFL" probe "$D/at_limit.json" --points "$D/p.txt"
# The floor map decides its pairs over its extent: these 33 spheres, side by side, block each
# other nowhere over it and are drawn; 40 in a column do, and the map's own table refuses them.
at "$SREFL" floor "$D/spheres33.json" -o "$D/m.pfm" --size 8 8
# column NAME LIGHTS SPHERES DISCS: a column of spheres over a disc, all over a grid of lights.
column() {
    python3 - "$D/$1.json" "${@:2}" <<'PY'
import json, sys
out, L, S, C = sys.argv[1], *map(int, sys.argv[2:5])
objs = [{"type": "sphere", "center": [0.02 * (i % 2), 2 + 0.25 * i, 0], "radius": 0.1} for i in range(S)]
objs += [{"type": "circle", "center": [0, 1.5, 0], "radius": 0.1}] * C
lights = [{"position": [0.01 * (i % 8) - 0.04, 0.5, 0.01 * (i // 8) - 0.02]} for i in range(L)]
json.dump({"lights": lights, "objects": objs}, open(out, "w"))
PY
}
column column40 1 40 0
past 2 "srefl: $D/column40.json: objects: the floor shader's occlusion takes at most 32 objects of a kind that block another's light" \
    "$SREFL" floor "$D/column40.json" -o "$D/m.pfm" --size 8 8
at "$SREFL" probe "$D/spheres33.json" --points "$D/p.txt" --cpu
at "$SREFL" probe "$D/spheres33.json" --points "$D/p.txt" --method paper
scene spheres33_off 1 33 0 0 0 0
at "$SREFL" probe "$D/spheres33_off.json" --points "$D/p.txt"
for kind in "discs 0 33 0 0" "cylinders 0 0 33 0" "polygons 0 0 0 33"; do
    set -- $kind
    scene "$1" 1 "$2" "$3" "$4" "$5" 1
    past 2 "srefl: $D/$1.json: objects: with occlusion, at most 32 $1 (has 33)$masks" \
        "$SREFL" probe "$D/$1.json" --points "$D/p.txt"
    scene "$1_at" 1 $(($2 ? 32 : 0)) $(($3 ? 32 : 0)) $(($4 ? 32 : 0)) $(($5 ? 32 : 0)) 1
    at "$SREFL" probe "$D/$1_at.json" --points "$D/p.txt"
done

# 2. With occlusion, at most 1024 (16 KiB / 16) light x object terms and blockers' vec4s together:
# 31 lights x 32 objects + 31 spheres' 1 vec4 + a disc's 2 = 1025; 31 x 32 + 32 spheres = 1024.
scene terms_past 31 31 1 0 0 1
past 2 "srefl: $D/terms_past.json: objects: with occlusion, at most 1024 light x object terms and blockers' vec4s (has 31 x 32 + 33): the floor shader's 16 KiB occlusion block" \
    "$SREFL" probe "$D/terms_past.json" --points "$D/p.txt"
column terms_column 31 32 1
past 2 "srefl: $D/terms_column.json: objects: the floor shader's occlusion takes at most 1024 light x object terms and blockers' vec4s together" \
    "$SREFL" floor "$D/terms_column.json" -o "$D/m.pfm" --size 8 8
scene terms_at 31 32 0 0 0 1
at "$SREFL" probe "$D/terms_at.json" --points "$D/p.txt"

# 3. The slow one: 341 cylinders x 1024 lights with occlusion (loading it takes about a second);
# too many for the floor map to decide its pairs up front (lights x objects^2 > 1e6): the counts.
scene slow 1024 0 0 341 0 1
past 5 "srefl: $D/slow.json: objects: with occlusion, at most 32 cylinders (has 341)$masks" \
    "$SREFL" floor "$D/slow.json" -o "$D/m.pfm" --size 8 8

# 4. The pair blocks, at most GL_MAX_UNIFORM_BLOCK_SIZE bytes (this driver's: read from the
# message): light x horizontal disc (32 B) and light x sphere (16 B) pairs, 1024 lights.
for kind in "sphere 1" "horizontal-disc 0"; do
    set -- $kind
    what=${1/-/ }
    scene pairs_max 1024 $(($2 ? 512 : 0)) $(($2 ? 0 : 512)) 0 0 0
    "$SREFL" probe "$D/pairs_max.json" --points "$D/p.txt" >/dev/null 2>"$D/err"
    max=$(sed -n "s/.*objects: at most \([0-9]*\) light x $what pairs (has 1024 x 512).*/\1/p" "$D/err")
    [ -n "$max" ] || { fail "1024 lights x 512 ${what}s: $(cat "$D/err")"; continue; }
    n=$((max / 1024))
    [ "$n" -ge 1 ] && [ "$n" -lt 512 ] || continue
    bytes=$(sed -n 's/.*GL_MAX_UNIFORM_BLOCK_SIZE is \([0-9]*\) bytes/\1/p' "$D/err")
    scene pairs_past 1024 $(($2 ? n + 1 : 0)) $(($2 ? 0 : n + 1)) 0 0 0
    past 2 "srefl: $D/pairs_past.json: objects: at most $max light x $what pairs (has 1024 x $((n + 1))): this OpenGL's GL_MAX_UNIFORM_BLOCK_SIZE is $bytes bytes" \
        "$SREFL" probe "$D/pairs_past.json" --points "$D/p.txt"
    scene pairs_at 1024 $(($2 ? n : 0)) $(($2 ? 0 : n)) 0 0 0
    at "$SREFL" probe "$D/pairs_at.json" --points "$D/p.txt"
done

# 5. Light x polygon pairs (56, the 16 KiB block), refused at load as before.
scene polygon_pairs 2 0 0 0 29 0
past 2 "srefl: $D/polygon_pairs.json: objects: at most 56 light x polygon pairs (has 2 x 29)" \
    "$SREFL" probe "$D/polygon_pairs.json" --points "$D/p.txt"
scene polygon_pairs_at 2 0 0 0 28 0
at "$SREFL" probe "$D/polygon_pairs_at.json" --points "$D/p.txt" --method paper

[ "$failures" -eq 0 ] && echo "limits: all checks passed"
exit $((failures > 0))
