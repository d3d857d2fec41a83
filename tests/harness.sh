# harness.sh - what the command-line tests share; source it with the hoistdyn path as $1.
# Sets B (the binary), tmp (a scratch folder removed on exit, also the working folder),
# ok / fail (one line each, counted), run (sets rc; output in $tmp/out.txt, $tmp/err.txt)
# and finish (the closing "N passed, M failed" line and the exit status).
B=${1:?usage: $0 /path/to/hoistdyn}
if [ ! -x "$B" ]; then
    echo "FAIL: $B is not an executable"
    echo "0 passed, 1 failed"
    exit 1
fi
case $B in /*) ;; *) B=$(cd "$(dirname "$B")" && pwd)/$(basename "$B") ;; esac   # the tests cd into $tmp

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

passed=0
failed=0
ok()   { echo "ok  : $*"; passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

run() {
    "$B" "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"
    rc=$?
}

finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

first_err() { head -n 1 "$tmp/err.txt"; }

# refused DESCRIPTION NEEDLE PATH ARGS...: hoistdyn ARGS... must exit 2, name NEEDLE on stderr
# and leave PATH (the output the arguments name; "" when there is none to check) uncreated
refused() {
    local what=$1 needle=$2 path=$3
    shift 3
    run "$@"
    local why=""
    [ $rc -eq 2 ] || why="exit $rc, expected 2"
    grep -qF -- "$needle" err.txt || why="${why:+$why; }stderr does not mention '$needle'"
    [ -n "$path" ] && [ -e "$path" ] && why="${why:+$why; }$(basename "$path") created"
    if [ -z "$why" ]; then
        ok "bad input: $what -> $(first_err)"
    else
        fail "bad input: $what: $why; stderr '$(first_err)'"
    fi
    if [ -n "$path" ]; then rm -rf "$path"; fi
}

# bad DESCRIPTION NEEDLE ARGS...: refused with --out $tmp/outN
n_bad=0
bad() {
    local what=$1 needle=$2
    shift 2
    n_bad=$((n_bad + 1))
    refused "$what" "$needle" "$tmp/out$n_bad" "$@" --out "$tmp/out$n_bad"
}
