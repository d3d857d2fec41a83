#!/usr/bin/env bash
# Every study of the paper (docs/studies.md) into one folder, then gnuplot PNGs of it:
#   bash scripts/paper_studies.sh [OUT] [STUDY OPTIONS]     (default OUT = out/studies; make studies)
# The studies, the claims table (claims.json, claims.csv) and the HTML reports come from
# `hoistdyn study paper --out OUT` (the program is $HOISTDYN, default build/cli/hoistdyn);
# this script adds PNG plots for those who want image files. Further arguments go to the
# study (e.g. --jobs 1). Stops at the first failing command (set -e).
set -euo pipefail

B=${HOISTDYN:-build/cli/hoistdyn}
OUT=${1:-out/studies}
shift || true
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

if [ ! -x "$B" ]; then
    echo "paper_studies.sh: $B is not an executable (build first, or set HOISTDYN)" >&2
    exit 2
fi
"$B" study paper --out "$OUT" "$@"
if ! command -v gnuplot >/dev/null; then
    echo "paper_studies.sh: no gnuplot, no PNG plots (the HTML reports are written)" >&2
    exit 0
fi
gp() { gnuplot -e "$1" "$HERE/$2"; }
plots() {
    gp "dir='$1'" plot_run.gp
    gp "dir='$1'; ch='C1_U_dyn'" plot_analysis.gp
}

# Overlay of one channel of several runs: overlay OUT.png TITLE CHANNEL SCALE YLABEL DIR:LABEL...
overlay() {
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

V=$OUT/variants
plots "$V/tensioned"
plots "$V/traditional"
gp "dir='$V/modes-tensioned'" plot_modes.gp
gp "dir='$V/modes-traditional'" plot_modes.gp
overlay "$V/C1_U_dyn.png" "ascending conveyance C1: tensioned vs traditional (F_T = 7e4 N, c_p = 0)" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$V/traditional:traditional" "$V/tensioned:tensioned"
overlay "$V/C2_U_dyn.png" "descending conveyance C2: tensioned vs traditional" C2_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$V/traditional:traditional" "$V/tensioned:tensioned"

T=$OUT/terminal-tension
gp "dir='$T'; xlabel='terminal tension F_T [N]'" plot_sweep.gp
overlay "$T/C1_U_total.png" "ascending conveyance C1, total displacement, by terminal tension" C1_U_total 1 \
    "longitudinal displacement [m]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"
overlay "$T/C1_U_dyn.png" "ascending conveyance C1, dynamic displacement, by terminal tension" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"
overlay "$T/P_U_total.png" "tensioned pulley, total displacement, by terminal tension" P_U_total 1 \
    "longitudinal displacement [m]" "$T/ft-7e4:F_T = 7e4 N" "$T/ft-1e5:1e5 N" "$T/ft-1.5e5:1.5e5 N" "$T/ft-2e5:2e5 N"

D=$OUT/pulley-damping
for cp in 0 5e4 2e5; do plots "$D/cp-$cp"; done
overlay "$D/C1_U_dyn.png" "ascending conveyance C1 by pulley damping (F_T = 7e4 N)" C1_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"
overlay "$D/P_U_dyn.png" "tensioned pulley by pulley damping" P_U_dyn 1e3 \
    "dynamic longitudinal displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"
overlay "$D/C1_Y.png" "lateral displacement of C1 by pulley damping (Fig. 19)" C1_Y 1e3 \
    "lateral displacement [mm]" "$D/cp-0:c_p = 0" "$D/cp-5e4:c_p = 5e4 N s/m" "$D/cp-2e5:c_p = 2e5 N s/m"

gp "dir='$OUT/damping-sweep'; xlabel='pulley damping c_p [N s/m]'" plot_sweep.gp
R=$OUT/running-speed
gp "dir='$R'; xlabel='running speed V_max [m/s]'" plot_sweep.gp
# the speeds the study ran, from its folders v-<speed>
runs=() speeds=""
for d in "$R"/v-*; do
    [ -d "$d" ] || continue
    v=${d##*/v-}
    runs+=("$d:V_{max} = $v m/s")
    speeds="$speeds $v"
done
gp "dir='$R/modes'; vmax='${speeds# }'" plot_modes.gp
overlay "$R/C1_U_dyn.png" "ascending conveyance C1 by running speed" C1_U_dyn 1e3 "dynamic longitudinal displacement [mm]" "${runs[@]}"
overlay "$R/P_U_dyn.png" "tensioned pulley by running speed" P_U_dyn 1e3 "dynamic longitudinal displacement [mm]" "${runs[@]}"
echo "plots in $OUT/ (docs/studies.md describes them); open $OUT/report.html"
