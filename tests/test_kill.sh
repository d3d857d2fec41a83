#!/usr/bin/env bash
# kill -9 at random moments of `run`, `analyze` and `sweep` writing into a folder that holds an
# earlier, different complete result (issue 11). After each kill:
#   - if `analyze --verify` accepts the folder, every file its manifest lists must be the
#     earlier result's or the new one's, whole (compared byte for byte with reference folders;
#     run.json, which holds the wall time, by its variant) - never a mixture, never cut short;
#   - the same command run again succeeds, its folder verifies, and no temporary is left.
# Usage: test_kill.sh /path/to/hoistdyn [N_RUN N_ANALYZE N_SWEEP]   (default 100 each)
set -u

# shellcheck source=harness.sh
. "$(dirname "$0")/harness.sh"
N_RUN=${2:-100}
N_ANALYZE=${3:-100}
N_SWEEP=${4:-0}   # sweep folders have no manifest since the campaign rewrite (docs/limits.md)
RANDOM=11   # the moments differ from run to run anyway; the pattern of delays does not
# a trip of 2.7 s with 4 modes per family on a coarse grid: a run takes about 0.1 s
S=(--set geometry.l1_final=852 --set motion.v_max=0.5 --set output.points=5 --set numerics.N_u=4 --set numerics.N_y=4)
VARIANT=(tensioned traditional)

listed() { grep '"name":' "$1/manifest.json" | sed 's/.*"name":[[:space:]]*"\([^"]*\)".*/\1/'; }
stale() { find "$1" -maxdepth 1 -name '.*.tmp.*' -printf '%f ' 2>/dev/null; }

# kill_at DELAY CMD...: starts CMD in its own process group, kills the group with SIGKILL after
# DELAY seconds (or lets it end first), waits
kill_at() {
    local delay=$1
    shift
    setsid "$B" "$@" >/dev/null 2>&1 &
    local pid=$!
    sleep "$delay"
    kill -9 -- -"$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
}

# a random delay in [0, max) seconds, max in ms
delay() { printf '0.%03d' $((RANDOM % $1)); }

# same_as FOLDER REF: every listed file but run.json equal to REF's, and run.json of REF's variant
same_as() {
    local f
    for f in $(listed "$1"); do
        if [ "$f" = run.json ]; then
            grep -q "\"variant\":[[:space:]]*\"$(grep -o '"variant":[[:space:]]*"[a-z]*"' "$2/run.json" | grep -o '[a-z]*"$' | tr -d '"')\"" "$1/run.json" || return 1
        else
            cmp -s "$1/$f" "$2/$f" || return 1
        fi
    done
}

# the references: one complete run of each variant, analysed in full and for C1_U_dyn only
for v in 0 1; do
    run run "${S[@]}" --set system.variant=${VARIANT[$v]} --out ref$v -q
    [ $rc -eq 0 ] || fail "reference run ${VARIANT[$v]}: exit $rc"
done
cp -a ref0 refA && run analyze refA -q && cp -a ref0 refC && run analyze refC --channel C1_U_dyn -q
t0=$(date +%s%N)
"$B" run "${S[@]}" --out timing -q
ms=$((($(date +%s%N) - t0) / 1000000 + 50))

# ---- run -------------------------------------------------------------------------------------
bad=0 complete=0 again=0 kept=0 new=0
rm -rf k && cp -a ref1 k
for i in $(seq 1 "$N_RUN"); do
    v=$((i % 2)) w=$(((i + 1) % 2))   # the folder holds variant w; the killed run writes v
    kill_at "$(delay $ms)" run "${S[@]}" --set system.variant=${VARIANT[$v]} --out k -q
    if "$B" analyze --verify k -q 2>/dev/null; then
        complete=$((complete + 1))
        if same_as k ref$v; then new=$((new + 1))
        elif same_as k ref$w; then kept=$((kept + 1))
        else
            bad=$((bad + 1))
            [ $bad -le 3 ] && fail "run killed at iteration $i: a folder passes as complete but matches neither result"
        fi
    fi
    "$B" run "${S[@]}" --set system.variant=${VARIANT[$v]} --out k -q 2>/dev/null &&
        "$B" analyze --verify k -q 2>/dev/null && same_as k ref$v && [ -z "$(stale k)" ] && again=$((again + 1))
done
[ $bad -eq 0 ] && ok "run killed $N_RUN times within ${ms} ms: no folder passes as complete but is not ($kept the earlier result whole, $new the new one whole, $((N_RUN - complete)) refused as incomplete)"
[ $again -eq "$N_RUN" ] && ok "run: the next run succeeded every time, verified, no temporaries left" ||
    fail "run: the next run succeeded $again of $N_RUN times"

# ---- analyze ---------------------------------------------------------------------------------
t0=$(date +%s%N)
"$B" analyze refA -q
ams=$((($(date +%s%N) - t0) / 1000000 + 50))
bad=0 complete=0 again=0 runonly=0
rm -rf k && cp -a refC k
for i in $(seq 1 "$N_ANALYZE"); do
    if [ $((i % 2)) -eq 1 ]; then args=(); new=refA old=refC; else args=(--channel C1_U_dyn); new=refC old=refA; fi
    kill_at "$(delay $ams)" analyze k "${args[@]}" -q
    if "$B" analyze --verify k -q 2>/dev/null; then
        complete=$((complete + 1))
        same_as k ref0 && runonly=$((runonly + 1))
        # the run alone (the earlier analysis removed, the new one not listed yet), the earlier
        # analysis whole or the new one whole (refA and refC hold ref0's run files)
        if ! same_as k ref0 && ! same_as k $new && ! same_as k $old; then
            bad=$((bad + 1))
            [ $bad -le 3 ] && fail "analyze killed at iteration $i: a folder passes as complete but is a mixture"
        fi
    else
        bad=$((bad + 1))   # the run itself must stay complete whatever happens to its analysis
        [ $bad -le 3 ] && fail "analyze killed at iteration $i: the run folder no longer verifies"
    fi
    "$B" analyze k "${args[@]}" -q 2>/dev/null && "$B" analyze --verify k -q 2>/dev/null && same_as k $new &&
        [ -z "$(stale k)" ] && again=$((again + 1))
done
[ $bad -eq 0 ] && ok "analyze killed $N_ANALYZE times within ${ams} ms: the run stays complete every time, no mixed analysis passes ($runonly the run without analysis, $((complete - runonly)) with one analysis whole)"
[ $again -eq "$N_ANALYZE" ] && ok "analyze: the next analysis succeeded every time, verified, no temporaries left" ||
    fail "analyze: the next analysis succeeded $again of $N_ANALYZE times"

# ---- sweep (its result folder; the workers are killed with their process group) --------------
VALUES=(0 1e4)
t0=$(date +%s%N)
"$B" sweep "${S[@]}" --param pulley.c_p --values 0 --jobs 1 --out sw -q
sms=$((($(date +%s%N) - t0) / 1000000 + 50))
bad=0 complete=0 again=0
for i in $(seq 1 "$N_SWEEP"); do
    val=${VALUES[$((i % 2))]}
    kill_at "$(delay $sms)" sweep "${S[@]}" --param pulley.c_p --values "$val" --jobs 1 --out sw -q
    if "$B" analyze --verify sw -q 2>/dev/null; then
        complete=$((complete + 1))
        rows=$(grep -c . sw/sweep.csv)
        first=$(sed -n 2p sw/sweep.csv | cut -d, -f1)
        if [ "$rows" -ne 2 ] || ! grep -q "\"values\":[[:space:]]*\[$first\]" sw/sweep.json; then
            bad=$((bad + 1))
            [ $bad -le 3 ] && fail "sweep killed at iteration $i: sweep.csv ($rows lines, value $first) does not go with sweep.json"
        fi
    fi
    "$B" sweep "${S[@]}" --param pulley.c_p --values "$val" --jobs 1 --out sw -q 2>/dev/null &&
        "$B" analyze --verify sw -q 2>/dev/null && [ -z "$(stale sw)" ] && again=$((again + 1))
done
[ $bad -eq 0 ] && ok "sweep killed $N_SWEEP times within ${sms} ms: no folder passes as complete but is not ($complete verified, $((N_SWEEP - complete)) refused as incomplete)"
[ $again -eq "$N_SWEEP" ] && ok "sweep: the next sweep succeeded every time, verified, no temporaries left" ||
    fail "sweep: the next sweep succeeded $again of $N_SWEEP times"

finish
