#!/usr/bin/env bash
# The 81-run damping sweep of docs/studies.md (c_p = 0 to 8e5 by 1e4, 100 points per rope) as a
# campaign with --jobs 1, --jobs 2 and (an MPI build) mpirun -np 2, then the machinery's cost
# per run against a bare trip (bench_campaign). A benchmark, not a test: the numbers depend on
# the machine and on what else runs on it; the load average is printed with them.
#   bash benchmarks/bench_campaign.sh [BUILD_DIR] [OUT]    (default build, out/bench-campaign)
set -euo pipefail

BUILD=${1:-build}
OUT=${2:-out/bench-campaign}
B=$BUILD/cli/hoistdyn
SWEEP=(sweep --param pulley.c_p --values 0:8e5:1e4 --fields-points 100 --restart -q)
mkdir -p "$OUT"

field() { sed -n "s/.*\"$2\":[[:space:]]*\([-0-9.e+]*\).*/\1/p" "$1/sweep.json" | head -n 1; }
report() {
    local dir=$1 what=$2 wall sum
    wall=$(field "$dir" wall_time_s)
    sum=$(field "$dir" runs_wall_time_sum_s)
    awk -v w="$wall" -v s="$sum" -v what="$what" -v l="$(cut -d' ' -f1 /proc/loadavg)" \
        'BEGIN { printf "  %-16s %7.1f s wall, %5.2f s per run, trips %6.1f s in all (%.2f s each), load %s\n",
                 what, w, w / 81, s, s / 81, l }'
}

echo "81-run damping sweep ($(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'))"
"$B" "${SWEEP[@]}" --jobs 1 --out "$OUT/jobs1"
report "$OUT/jobs1" "--jobs 1"
"$B" "${SWEEP[@]}" --jobs 2 --out "$OUT/jobs2"
report "$OUT/jobs2" "--jobs 2"
if command -v mpirun >/dev/null && ldd "$B" | grep -q libmpi; then
    [ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    t0=$(date +%s.%N)
    mpirun -np 2 --oversubscribe "$B" "${SWEEP[@]}" --out "$OUT/mpi2"
    t1=$(date +%s.%N)
    report "$OUT/mpi2" "mpirun -np 2"
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "  %-16s %7.1f s from mpirun to its end (start-up included)\n", "", b - a }'
else
    echo "  mpirun -np 2     skipped: $B is built without HD_WITH_MPI"
fi
rows_but_wall() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i } { $w = ""; print }' "$1"; }
same=yes
for d in jobs2 mpi2; do
    [ -e "$OUT/$d/sweep.csv" ] || continue
    [ "$(rows_but_wall "$OUT/jobs1/sweep.csv")" = "$(rows_but_wall "$OUT/$d/sweep.csv")" ] || same=no
done
echo "  rows identical but wall_s: $same"
"$BUILD/benchmarks/bench_campaign" "$OUT"
