#!/usr/bin/env bash
# Plugin loading from the command line: an unknown backend and a plugin of the wrong
# interface version both fail with exit status 2 and a message naming what is available;
# nothing is written. Usage: test_plugins.sh HOISTDYN TEST_PLUGIN_DIR
set -u
bin=$1 plugdir=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
check() { if eval "$2"; then echo "ok  : $1"; pass=$((pass + 1)); else echo "FAIL: $1"; fail=$((fail + 1)); fi; }

"$bin" run --backend=nosuch --out "$tmp/a" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "unknown backend: exit 2 (got $rc)" '[ $rc -eq 2 ]'
check "unknown backend: message names it and lists the available ones: $(head -c 200 "$tmp/err")" \
  'grep -q "\"nosuch\"" "$tmp/err" && grep -q "Available backends: native, native-cosim" "$tmp/err"'
check "unknown backend: no output folder" '[ ! -e "$tmp/a" ]'

HOISTDYN_PLUGIN_PATH=$plugdir "$bin" run --backend badversion --out "$tmp/b" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "wrong interface version: exit 2 (got $rc)" '[ $rc -eq 2 ]'
check "wrong interface version: says so and lists the available ones: $(head -c 300 "$tmp/err")" \
  'grep -q "interface version 999" "$tmp/err" && grep -q "Available backends: native" "$tmp/err"'
check "wrong interface version: no output folder" '[ ! -e "$tmp/b" ]'

HOISTDYN_PLUGIN_PATH=$plugdir "$bin" backends >"$tmp/out" 2>&1; rc=$?
check "backends lists the broken plugin as not loading (exit $rc)" '[ $rc -eq 0 ] && grep -q "badversion.*does not load" "$tmp/out"'
check "backends lists native and native-cosim with their precision" \
  'grep -q "^native .*double" "$tmp/out" && grep -q "^native-cosim .*double" "$tmp/out"'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
