#!/usr/bin/env bash
# `srefl probe` at the command line (contract: "Light on any surface"; docs/usage.md, "probe"):
# one line per receiver in order, %.9g; a zero normal or a malformed line is exit 2 naming the
# line; comments and blank lines are skipped; GPU and --cpu agree; a wall beside the paper's
# Fig. 3 patch is lit with I N.(L' - F)/|L' - F|^3 (L' = (0.5, 3, 0)), facing away 0.
set -u
SREFL="$1"
ROOT="$2/.."
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../support/cli_expect.sh"
SCENE="$ROOT/scenes/paper_fig3_circle_offset.json"
cat >"$DIR/wall.txt" <<'PTS'
# the wall x = -2 facing +x, beside the floor patch
-2 0.2 0   1 0 0

-2 0.2 0  -1 0 0   # facing away
-2 1.0 0   2 0 0   # above the cone's edge, normal not unit
0 0 0 0 1 0
PTS
expect 0 "" "$SREFL" probe "$SCENE" --points "$DIR/wall.txt" --cpu
cp "$DIR/out" "$DIR/cpu"
[ "$(wc -l <"$DIR/cpu")" -eq 4 ] || fail "4 receivers, $(wc -l <"$DIR/cpu") lines"
python3 - "$DIR/cpu" <<'PY' || fail "the wall's values"
import sys
v = [float(x) for x in open(sys.argv[1])]
# F = (-2, 0.2, 0), L' = (0.5, 3, 0): N.(L' - F) = 2.5, |L' - F|^2 = 2.5^2 + 2.8^2
e = 2.5 / (2.5**2 + 2.8**2) ** 1.5
assert abs(v[0] - e) <= 1e-8 * e, (v[0], e)
assert v[1] == 0.0 and v[2] == 0.0, v
# the floor below the disc's center: inside the patch, E = 3/|(0.5, 3, 0)|^3
e = 3.0 / (0.25 + 9.0) ** 1.5
assert abs(v[3] - e) <= 1e-8 * e, (v[3], e)
PY
"$SREFL" probe "$SCENE" --points "$DIR/wall.txt" >"$DIR/gpu" 2>"$DIR/err"
rc=$?
if [ $rc -eq 3 ]; then
    echo "no OpenGL context: the GPU half skipped"
elif [ $rc -ne 0 ]; then
    fail "GPU probe exit $rc: $(cat "$DIR/err")"
else
    python3 - "$DIR/gpu" "$DIR/cpu" <<'PY' || fail "GPU and --cpu differ"
import sys
g = [float(x) for x in open(sys.argv[1])]
c = [float(x) for x in open(sys.argv[2])]
assert len(g) == len(c) and all(abs(a - b) <= 1e-5 * abs(b) for a, b in zip(g, c)), (g, c)
PY
fi
printf '0 0 0 0 1 0\n\n# x\n1 2 3 0 0 0\n' >"$DIR/zero.txt"
expect 2 "^srefl: .*zero.txt: line 4: the normal \(nx ny nz\) is zero$" "$SREFL" probe "$SCENE" --points "$DIR/zero.txt" --cpu
expect 2 "zero.txt: line 4: " "$SREFL" probe "$SCENE" --points "$DIR/zero.txt"
printf '0 0 0 0 1\n' >"$DIR/short.txt"
expect 2 "short.txt: line 1: needs 6 numbers" "$SREFL" probe "$SCENE" --points "$DIR/short.txt" --cpu
printf '0 0 0 0 1 z\n' >"$DIR/word.txt"
expect 2 "word.txt: line 1: not a finite number: \"z\"" "$SREFL" probe "$SCENE" --points "$DIR/word.txt" --cpu
expect 2 "missing.txt: cannot be opened" "$SREFL" probe "$SCENE" --points "$DIR/missing.txt" --cpu
expect 2 "needs --points" "$SREFL" probe "$SCENE" --cpu
expect 2 "probe --method: paper or exact" "$SREFL" probe "$SCENE" --points "$DIR/wall.txt" --method splat --cpu
# A receiver's value does not depend on the others: near receivers print the same bits with far
# ones (10^7 away, inside the disc's reflected cone) in the file as without them (they moved them
# by 0.3 % when the pass's origin was the receivers' mean), and GPU and --cpu agree at every one.
# Past 1e7, the scene's coordinate bound: exit 2 naming the line (1e30 overflowed float32).
printf -- '-1 0 0.2 0 1 0\n0.3 0 -0.4 0 1 0\n-2 0.2 0 1 0 0\n' >"$DIR/near.txt"
{ cat "$DIR/near.txt"; printf -- '-5e6 -1e7 0 0 1 0\n-4e6 -1e7 1e6 0 1 0\n'; } >"$DIR/far.txt"
printf '1e30 0 1e30 0 1 0\n' >"$DIR/farther.txt"
expect 2 "farther.txt: line 1: the point's coordinates must be in \[-1e\+07, 1e\+07\], x is 1e30$" "$SREFL" probe "$SCENE" --points "$DIR/farther.txt" --cpu
"$SREFL" probe "$SCENE" --points "$DIR/near.txt" >"$DIR/near.gpu" 2>"$DIR/err"
rc=$?
if [ $rc -eq 0 ]; then
    expect 2 "farther.txt: line 1: " "$SREFL" probe "$SCENE" --points "$DIR/farther.txt"
    expect 0 "" "$SREFL" probe "$SCENE" --points "$DIR/far.txt"
    [ "$(head -3 "$DIR/out")" = "$(cat "$DIR/near.gpu")" ] ||
        fail "a far receiver moved the near ones: $(tr '\n' ' ' <"$DIR/near.gpu") against $(head -3 "$DIR/out" | tr '\n' ' ')"
    cp "$DIR/out" "$DIR/far.gpu"
    expect 0 "" "$SREFL" probe "$SCENE" --points "$DIR/far.txt" --cpu
    python3 - "$DIR/far.gpu" "$DIR/out" <<'PY' || fail "GPU and --cpu differ at the far receivers"
import sys
g = [float(x) for x in open(sys.argv[1])]
c = [float(x) for x in open(sys.argv[2])]
assert len(g) == len(c) == 5 and c[3] > 0 and c[4] > 0, (g, c)
assert all(abs(a - b) <= 1e-5 * abs(b) for a, b in zip(g, c)), (g, c)
PY
elif [ $rc -ne 3 ]; then
    fail "GPU probe exit $rc: $(cat "$DIR/err")"
fi
: >"$DIR/empty.txt"
expect 0 "" "$SREFL" probe "$SCENE" --points "$DIR/empty.txt"
[ -s "$DIR/out" ] && fail "no receivers, some output"
[ $failures -eq 0 ] && echo "probe: all passed"
exit $((failures > 0))
