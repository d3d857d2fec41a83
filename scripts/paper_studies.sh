#!/usr/bin/env bash
# Every study of the paper (MODEL.md section 10) into one folder, with plots:
#   bash scripts/paper_studies.sh [OUT]          (default OUT = out/studies; make studies)
# The program is $HOISTDYN (default build/cli/hoistdyn). docs/studies.md lists what each
# folder holds and the measured results. Takes about a minute on two cores, most of it the
# 81-run damping sweep. Stops at the first failing command (set -e).
set -euo pipefail

B=${HOISTDYN:-build/cli/hoistdyn}
OUT=${1:-out/studies}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# The paper places 100 observation points on every rope (Fig. 20); Q_total depends on it.
POINTS=100

if [ ! -x "$B" ]; then
    echo "paper_studies.sh: $B is not an executable (build first, or set HOISTDYN)" >&2
    exit 2
fi
if command -v gnuplot >/dev/null; then PLOT=1; else PLOT=0; echo "paper_studies.sh: no gnuplot, no plots" >&2; fi
mkdir -p "$OUT"

t_start=$EPOCHREALTIME
step() { printf '\n=== %s (%s s so far)\n' "$*" "$(awk -v a="$t_start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')"; }
gp() { [ "$PLOT" -eq 0 ] || gnuplot -e "$1" "$HERE/$2"; }

# A run with its analysis and the standard plots.
run_analyze() {
    local dir=$1
    shift
    "$B" run "$@" --set output.points=$POINTS --out "$dir" -q
    "$B" analyze "$dir" -q
    gp "dir='$dir'" plot_run.gp
    gp "dir='$dir'; ch='C1_U_dyn'" plot_analysis.gp
}

# Overlay of one channel of several runs: overlay OUT.png TITLE CHANNEL SCALE YLABEL DIR:LABEL...
overlay() {
    [ "$PLOT" -eq 1 ] || return 0
    local png=$1 title=$2 ch=$3 scale=$4 ylabel=$5
    shift 5
    local plots="" sep=""
    for arg in "$@"; do
        plots="$plots$sep'${arg%%:*}/timeseries.csv' using 't':(column('$ch')*$scale) with lines lw 1.3 title '${arg#*:}'"
        sep=", "
    done
    gnuplot <<EOF
set datafile separator ","
set terminal pngcairo size 1400,600 font "DejaVu Sans,11"
set output "$png"
set title "$title" noenhanced
set grid
set key top right
set xlabel "t [s]"
set ylabel "$ylabel"
plot $plots
EOF
}

# ---- 1. traditional vs tensioned (Figures 2 to 8) ---------------------------------------
step "traditional vs tensioned"
V=$OUT/variants
run_analyze "$V/tensioned"
run_analyze "$V/traditional" --set system.variant=traditional
"$B" modes --along --out "$V/modes-tensioned" > "$V/modes-tensioned.txt"
"$B" modes --along --set system.variant=traditional --out "$V/modes-traditional" > "$V/modes-traditional.txt"
# one-row sweeps: the two variants summarised like every sweep row (same columns, same analysis).
# Every sweep here starts anew (--restart): a journal left by an earlier build is not resumed.
"$B" sweep --restart --param pulley.c_p --values 0 --fields-points $POINTS --out "$V/row-tensioned" -q
"$B" sweep --restart --param pulley.c_p --values 0 --set system.variant=traditional --fields-points $POINTS \
    --out "$V/row-traditional" -q
gp "dir='$V/modes-tensioned'" plot_modes.gp
gp "dir='$V/modes-traditional'" plot_modes.gp
overlay "$V/C1_U_dyn.png" "ascending conveyance C1: tensioned vs traditional (F_T = 7e4 N, c_p = 0)" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$V/traditional:traditional" "$V/tensioned:tensioned"
overlay "$V/C2_U_dyn.png" "descending conveyance C2: tensioned vs traditional" C2_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$V/traditional:traditional" "$V/tensioned:tensioned"

# ---- 2. terminal tension (Figures 9 to 11) ----------------------------------------------
step "terminal tension F_T = 7e4, 1e5, 1.5e5, 2e5 N"
T=$OUT/terminal-tension
"$B" sweep --restart --param pulley.F_T --values 7e4,1e5,1.5e5,2e5 --fields-points $POINTS --out "$T" | tee "$T.txt"
gp "dir='$T'; xlabel='terminal tension F_T [N]'" plot_sweep.gp
# the total displacement (static + dynamic) of Figures 9 to 11 needs the runs themselves
for ft in 7e4 1e5 1.5e5 2e5; do "$B" run --set pulley.F_T=$ft --no-fields --out "$T/ft-$ft" -q; done
overlay "$T/C1_U_total.png" "ascending conveyance C1, total displacement, by terminal tension" C1_U_total 1 \
    "longitudinal displacement [m]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"
overlay "$T/P_U_total.png" "tensioned pulley, total displacement, by terminal tension" P_U_total 1 \
    "longitudinal displacement [m]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"
overlay "$T/C1_U_dyn.png" "ascending conveyance C1, dynamic displacement, by terminal tension" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"

# ---- 3. pulley damping (Figures 12 to 19) -----------------------------------------------
step "pulley damping c_p = 0, 5e4, 2e5 N s/m"
D=$OUT/pulley-damping
for cp in 0 5e4 2e5; do run_analyze "$D/cp-$cp" --set pulley.c_p=$cp; done
overlay "$D/C1_U_dyn.png" "ascending conveyance C1 by pulley damping (F_T = 7e4 N)" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"
overlay "$D/P_U_dyn.png" "tensioned pulley by pulley damping" P_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"
overlay "$D/C1_Y.png" "lateral displacement of C1 by pulley damping (Fig. 19)" C1_Y 1e3 \
    "lateral displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"

# ---- 4. the damping sweep (Figure 20) ---------------------------------------------------
step "damping sweep c_p = 0 to 8e5 N s/m by 1e4 (81 runs)"
S=$OUT/damping-sweep
"$B" sweep --restart --param pulley.c_p --values 0:8e5:1e4 --fields-points $POINTS --out "$S" | tee "$S.txt"
gp "dir='$S'; xlabel='pulley damping c_p [N s/m]'" plot_sweep.gp

# ---- 5. running speed (Figures 21 to 25) ------------------------------------------------
step "running speed V_max = 12, 13.66, 15 m/s"
R=$OUT/running-speed
"$B" sweep --restart --param motion.v_max --values 12,13.66,15 --fields-points $POINTS --out "$R" | tee "$R.txt"
gp "dir='$R'; xlabel='running speed V_max [m/s]'" plot_sweep.gp
"$B" modes --along --vmax 12,13.66,15 --out "$R/modes" > "$R/modes.txt"
gp "dir='$R/modes'; vmax='12 13.66 15'" plot_modes.gp
# the time histories of Figures 21 to 23 need the runs themselves
for v in 12 13.66 15; do "$B" run --set motion.v_max=$v --no-fields --out "$R/v-$v" -q; done
overlay "$R/C1_U_dyn.png" "ascending conveyance C1 by running speed" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$R/v-12:V_{max} = 12 m/s" "$R/v-13.66:V_{max} = 13.66 m/s" "$R/v-15:V_{max} = 15 m/s"
overlay "$R/P_U_dyn.png" "tensioned pulley by running speed" P_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$R/v-12:V_{max} = 12 m/s" "$R/v-13.66:V_{max} = 13.66 m/s" "$R/v-15:V_{max} = 15 m/s"

step "done"
echo "results in $OUT/ (docs/studies.md describes them)"
