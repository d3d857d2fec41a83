#!/usr/bin/env bash
# hoistdyn sweep: a small damping sweep (rows, header, Q_total falling with c_p), the range
# form, the same rows from one process and from two workers, and refusals: bad keys, ranges
# and values exit 2 before anything runs and create no output folder; a run that fails
# numerically exits 1 and writes nothing.
# Usage: test_sweep.sh /path/to/hoistdyn        Needs only bash, coreutils, grep and awk.
set -u

# shellcheck source=harness.sh
. "$(dirname "$0")/harness.sh"
first_err() { head -n 1 "$tmp/err.txt" | cut -c1-200; }

# A short trip (l1 from 853 to 500 m) on a coarse grid: about half a second per run.
SMALL=(--set geometry.l1_final=500 --fields-points 11)

# column NAME of sweep.csv in DIR, row R (1 = first value)
cell() { awk -F, -v name="$2" -v r="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i }
                                         NR == r + 1 { print $c }' "$1/sweep.csv"; }

# ---- 1. help ----------------------------------------------------------------------------

run sweep --help
if [ $rc -eq 0 ] && grep -q '^Usage: hoistdyn sweep' out.txt; then
    ok "sweep --help: exit 0, usage"
else
    fail "sweep --help: exit $rc"
fi

# ---- 2. a list of two damping values, two workers ---------------------------------------

run sweep --param pulley.c_p --values 0,2e5 "${SMALL[@]}" --jobs 2 --out list
header=$(head -n 1 list/sweep.csv 2>/dev/null)
rows=$(($(wc -l <list/sweep.csv 2>/dev/null || echo 1) - 1))
if [ $rc -eq 0 ] && [ "$rows" -eq 2 ] && [[ $header == value,max_abs_C1_U_dyn,*Q_total,S_total,* ]]; then
    ok "list 0,2e5: exit 0, sweep.csv with the header and $rows rows"
else
    fail "list 0,2e5: exit $rc, $rows rows, header '$header', stderr '$(first_err)'"
fi
if [ -s list/sweep.json ] && grep -q '"param":[[:space:]]*"pulley.c_p"' list/sweep.json &&
   grep -q '"wall_time_s"' list/sweep.json && grep -q '"scenario"' list/sweep.json; then
    ok "sweep.json names the key and holds the scenario and the wall time"
else
    fail "sweep.json missing or incomplete"
fi
stray=$(find list -mindepth 1 ! -name sweep.csv ! -name sweep.json ! -name manifest.json -printf '%f ')
if [ -z "$stray" ] && [ ! -s err.txt ]; then
    ok "only sweep.csv, sweep.json and manifest.json written, no temporaries; no progress on a non-terminal"
else
    fail "stray files: '$stray'; stderr '$(first_err)'"
fi
if grep -q 'pulley.c_p: 2 values' out.txt; then
    ok "summary table on stdout: $(head -n 1 out.txt)"
else
    fail "no summary on stdout"
fi
q0=$(cell list Q_total 1)
q2=$(cell list Q_total 2)
if awk -v a="$q0" -v b="$q2" 'BEGIN { exit !(a > 0 && b < a) }'; then
    ok "Q_total falls with the pulley damper: $q0 m^2 (c_p = 0) -> $q2 m^2 (c_p = 2e5)"
else
    fail "Q_total does not fall: '$q0' -> '$q2'"
fi
p0=$(cell list max_abs_P_U_dyn 1)
if awk -v a="$p0" 'BEGIN { exit !(a > 0) }'; then
    ok "the tensioned system reports the pulley: max |P_U_dyn| = $p0 m"
else
    fail "max_abs_P_U_dyn empty: '$p0'"
fi

# ---- 3. the range form, in one process --------------------------------------------------

run sweep --param pulley.c_p --values 0:1e5:5e4 "${SMALL[@]}" --jobs 1 --out range
vals=$(awk -F, 'NR > 1 { printf "%s ", $1 }' range/sweep.csv 2>/dev/null)
if [ $rc -eq 0 ] && [ "$vals" = "0 50000 100000 " ]; then
    ok "range 0:1e5:5e4: the values $vals"
else
    fail "range 0:1e5:5e4: exit $rc, values '$vals', stderr '$(first_err)'"
fi
# c_p = 0 is in both sweeps: one process and a worker give the same numbers (all but the wall time)
row_but_wall() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i }
                           NR == 2 { $w = ""; print }' "$1/sweep.csv" 2>/dev/null; }
a=$(row_but_wall list)
b=$(row_but_wall range)
if [ -n "$a" ] && [ "$a" = "$b" ]; then
    ok "c_p = 0: identical rows from a forked worker and from the process itself"
else
    fail "c_p = 0 differs: '$a' vs '$b'"
fi
if grep -q '"workers":[[:space:]]*1' range/sweep.json; then
    ok "--jobs 1 runs in one process (sweep.json: workers 1)"
else
    fail "sweep.json does not say workers 1"
fi

# ---- 4. bad input: exit 2 before anything runs, no output folder ------------------------

# args... | what the message must contain (all of the |-separated words)
refuse() {
    local want=$1
    shift
    run sweep "$@" "${SMALL[@]}" --out bad
    local missing=""
    IFS='|' read -r -a words <<<"$want"
    for w in "${words[@]}"; do grep -qF -- "$w" err.txt || missing="$missing '$w'"; done
    if [ $rc -eq 2 ] && [ ! -e bad ] && [ -z "$missing" ]; then
        ok "sweep $*: exit 2, no folder: $(first_err)"
    else
        fail "sweep $*: exit $rc, folder $([ -e bad ] && echo created || echo absent), missing$missing in '$(first_err)'"
    fi
    rm -rf bad
}
refuse 'pulley.cp|unknown key'            --param pulley.cp --values 0,1
refuse '1:0:1|away from stop'             --param pulley.c_p --values 1:0:1
refuse '0:1e5:0|step 0'                   --param pulley.c_p --values 0:1e5:0
refuse 'pulley.c_p|>= 0|-1'               --param pulley.c_p --values 0,-1
refuse '0,abc|not a number'               --param pulley.c_p --values 0,abc
refuse 'pulley.c_p|>= 0|-1'               --param pulley.F_T --values 7e4 --set pulley.c_p=-1
refuse 'required'                         --param pulley.c_p

# ---- 5. a numerical failure: exit 1, nothing written ------------------------------------

run sweep --param numerics.newton_max_iter --values 12,1 "${SMALL[@]}" --out failing
if [ $rc -eq 1 ] && [ ! -e failing ] && grep -q 'numerics.newton_max_iter = 1) failed after reaching t = ' err.txt &&
   grep -q 'Newton did not converge' err.txt; then
    ok "a failing run: exit 1, no folder, value, time and reason: $(first_err | cut -c1-120)..."
else
    fail "a failing run: exit $rc, folder $([ -e failing ] && echo created || echo absent), '$(first_err)'"
fi

finish
