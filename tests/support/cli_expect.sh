# Sourced by the CLI test scripts (tests/cli/*.sh) after they set DIR (a temporary folder):
#   fail MESSAGE               counts a failure in $failures
#   expect CODE PATTERN CMD... CMD exits CODE and, if PATTERN, writes one stderr line matching it
#   row CODE 'LINE' CMD...     CMD exits CODE within 60 s and its stderr is exactly that one
#                              printable line ('': nothing); returns 1 where not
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
row() {
    local code="$1" line="$2"
    shift 2
    timeout 60 "$@" >"$DIR/out" 2>"$DIR/err"
    local rc=$?
    [ "$rc" -eq "$code" ] || { fail "$* -> exit $rc, expected $code: $(head -c 300 "$DIR/err" | cat -v)"; return 1; }
    [ -z "$line" ] || [ "$(wc -l <"$DIR/err")" -eq 1 ] || { fail "$* -> stderr is not one line: $(cat -v "$DIR/err")"; return 1; }
    [ "$(cat "$DIR/err")" = "$line" ] || { fail "$* -> stderr \"$(cat -v "$DIR/err")\", expected \"$line\""; return 1; }
    LC_ALL=C grep -q '[^[:print:]]' "$DIR/err" && { fail "$* -> stderr holds unprintable bytes: $(cat -v "$DIR/err")"; return 1; }
    return 0
}
