# Sourced by the CLI test scripts (tests/cli/*.sh) after they set DIR (a temporary folder):
#   fail MESSAGE               counts a failure in $failures
#   expect CODE PATTERN CMD... CMD exits CODE and, if PATTERN, writes one stderr line matching it
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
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
