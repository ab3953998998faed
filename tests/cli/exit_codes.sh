#!/usr/bin/env bash
# The contract's exit codes end to end (issue 5): 0 for a valid scene; 2 and one line
# "srefl: FILE: FIELD: what" naming the field for each kind of invalid scene; 2 for bad usage;
# 3 when no OpenGL context can be made (SREFL_DISABLE_EGL=1) for a GPU floor map; 0 for the same
# with --cpu.
set -u
SREFL="$1"
DIR="$(mktemp -d)"
trap 'rm -rf "$DIR"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN CMD...: exit code CODE, and (if PATTERN is not empty) stderr is one line
# matching the extended regex PATTERN.
expect() {
    local code="$1" pattern="$2"
    shift 2
    "$@" >"$DIR/out" 2>"$DIR/err"
    local rc=$?
    [ "$rc" -eq "$code" ] || { fail "$* -> exit $rc, expected $code: $(head -c 300 "$DIR/err")"; return; }
    if [ -n "$pattern" ]; then
        [ "$(wc -l <"$DIR/err")" -eq 1 ] || fail "$* -> stderr is not one line: $(cat "$DIR/err")"
        grep -Eq "$pattern" "$DIR/err" || fail "$* -> stderr \"$(cat "$DIR/err")\" does not match /$pattern/"
    fi
}

good='{"type": "circle", "center": [0, 2, 0], "radius": 0.5}'
scene() {  # scene NAME SECOND_OBJECT [LIGHT]: a scene whose objects[1] is SECOND_OBJECT
    printf '{"light": {"position": %s}, "objects": [%s, %s]}\n' "${3:-[0.2, 1, 0]}" "$good" "$2" >"$DIR/$1.json"
}
scene valid '{"type": "sphere", "center": [2, 2, 0], "radius": 0.5, "reflectance": 0.9}'
expect 0 "" "$SREFL" points "$DIR/valid.json"
grep -q '"reflects"' "$DIR/out" || fail "points printed no \"reflects\""

# Each invalid kind of the contract, in objects[1], named in the message.
f="$DIR"
scene radius_zero '{"type": "circle", "center": [0, 2, 0], "radius": 0}'
expect 2 "^srefl: $f/radius_zero.json: objects\[1\]\.radius: " "$SREFL" points "$DIR/radius_zero.json"
scene radius_negative '{"type": "sphere", "center": [3, 2, 0], "radius": -1}'
expect 2 "^srefl: $f/radius_negative.json: objects\[1\]\.radius: " "$SREFL" points "$DIR/radius_negative.json"
scene reflectance '{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "reflectance": 1.01}'
expect 2 "^srefl: $f/reflectance.json: objects\[1\]\.reflectance: " "$SREFL" points "$DIR/reflectance.json"
scene unknown_key '{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "colour": 1}'
expect 2 "^srefl: $f/unknown_key.json: objects\[1\]\.colour: " "$SREFL" points "$DIR/unknown_key.json"
scene wrong_type '{"type": "circle", "center": [0, "2", 0], "radius": 0.5}'
expect 2 "^srefl: $f/wrong_type.json: objects\[1\]\.center\[1\]: " "$SREFL" points "$DIR/wrong_type.json"
scene non_finite '{"type": "circle", "center": [0, 2, 0], "radius": 1e999}'
expect 2 "^srefl: $f/non_finite.json: objects\[1\]\.radius: " "$SREFL" points "$DIR/non_finite.json"
scene zero_normal '{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "normal": [0, 0, 0]}'
expect 2 "^srefl: $f/zero_normal.json: objects\[1\]\.normal: " "$SREFL" points "$DIR/zero_normal.json"
scene light_inside '{"type": "sphere", "center": [0, 1, 0], "radius": 0.5}' '[0, 1.2, 0]'
expect 2 "^srefl: $f/light_inside.json: objects\[1\]" "$SREFL" points "$DIR/light_inside.json"
scene bad_kind '{"type": "cube", "center": [0, 2, 0], "radius": 0.5}'
expect 2 "^srefl: $f/bad_kind.json: objects\[1\]\.type: " "$SREFL" points "$DIR/bad_kind.json"
printf '{"light": ' >"$DIR/truncated.json"
expect 2 "^srefl: $f/truncated.json: " "$SREFL" points "$DIR/truncated.json"
expect 2 "^srefl: $f/missing.json: " "$SREFL" points "$DIR/missing.json"

# Bad usage.
expect 2 "^srefl: " "$SREFL" nonsense
expect 2 "" "$SREFL"
expect 2 "^srefl: " "$SREFL" points
expect 2 "^srefl: " "$SREFL" points "$DIR/valid.json" extra
expect 2 "^srefl: " "$SREFL" floor "$DIR/valid.json" -o "$DIR/m.pfm" --size 0 4
expect 2 "^srefl: " "$SREFL" floor "$DIR/valid.json" -o "$DIR/m.pfm" --extent 1 1 0 0
expect 2 "^srefl: " "$SREFL" floor "$DIR/valid.json" -o "$DIR/m.txt"
expect 2 "^srefl: " "$SREFL" floor "$DIR/valid.json" -o "$DIR/m.pfm" --method best

# No OpenGL context: 3 on the GPU, 0 on the CPU.
expect 3 "^srefl: " env SREFL_DISABLE_EGL=1 "$SREFL" floor "$DIR/valid.json" -o "$DIR/gpu.pfm" --size 16 16
expect 0 "" env SREFL_DISABLE_EGL=1 "$SREFL" floor "$DIR/valid.json" -o "$DIR/cpu.pfm" --size 16 16 --cpu
[ -s "$DIR/cpu.pfm" ] || fail "--cpu wrote no map"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "exit codes: all as the contract says"
