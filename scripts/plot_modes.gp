# Natural frequencies along the trip (the paper's Figures 3 and 25):
#   hoistdyn modes --along --out out/modes
#   gnuplot -e "dir='out/modes'" scripts/plot_modes.gp
#   hoistdyn modes --along --vmax 12,13.66,15 --out out/speeds
#   gnuplot -e "dir='out/speeds'; vmax='12 13.66 15'" scripts/plot_modes.gp
# Optional: ymax_u, ymax_y (Hz) set the vertical ranges.
# Writes DIR/modes.png: the longitudinal (top) and lateral (bottom) mode families with the
# excitation f_e = v / (2 pi R_d) and its harmonics; the predicted resonances (crossings) are
# the circles (filled: beyond what the model's resolution carries, the grey line). With one V_max every family has its colour and the harmonics are dashed; with
# several, every V_max has its colour (families solid, f_e dashed), as in the paper's Fig. 25.
if (!exists("dir")) dir = "out"
fa = dir."/modes_along.csv"
fc = dir."/crossings.csv"
set datafile separator ","
set datafile columnheaders
stats fa using 1 nooutput
if (!exists("vmax")) vmax = sprintf("%g", STATS_min)
nv = words(vmax)
# number of families per field and of harmonics, from the header
nU = int(system("head -n 1 ".fa." | tr ',' '\\n' | grep -c '^U'"))
nY = int(system("head -n 1 ".fa." | tr ',' '\\n' | grep -c '^Y'"))
nH = int(system("head -n 1 ".fa." | tr ',' '\\n' | grep -c '^fe'"))
# the excitation's reach sets the longitudinal scale (the traditional system's higher modes
# climb to hundreds of Hz on the short rope); override with ymax_u / ymax_y
stats fa using (column(4 + nU + nY + nH)) nooutput
if (!exists("ymax_u")) ymax_u = 1.25 * STATS_max
if (!exists("ymax_y")) ymax_y = ymax_u
sel(v, x) = abs(column("vmax_m_s") - v) < 1e-9 * (1 + abs(v)) ? x : NaN
isfield(c) = strcol("mode")[1:1] eq c
set terminal pngcairo size 1400,1100 font "DejaVu Sans,11"
set output dir."/modes.png"
set multiplot layout 2,1 title "hoistdyn modes --along: ".dir
set grid
set key outside right top
set xlabel "t [s]"
# columns: vmax,t,s,l1, then U1..UnU, Y1..YnY, fe, fe_x2, ..., carried_U_Hz, carried_Y_Hz
cU(k) = 4 + k
cY(k) = 4 + nU + k
cH(h) = 4 + nU + nY + h
do for [pass = 1:2] {
    fld = pass == 1 ? "U" : "Y"
    nf = pass == 1 ? nU : nY
    set ylabel (pass == 1 ? "longitudinal natural frequency [Hz]" : "lateral natural frequency [Hz]")
    if (pass == 1) { set yrange [0:ymax_u] } else { set yrange [0:ymax_y] }
    if (nv == 1) {
        v = real(word(vmax, 1))
        plot for [k = 1:nf] fa using "t_s":(sel(v, column(pass == 1 ? cU(k) : cY(k)))) with lines lw 2 \
                 title (nf <= 12 ? fld.k : ""), \
             for [h = 1:nH] fa using "t_s":(sel(v, column(cH(h)))) with lines dt 1+h lw 1.5 lc "black" \
                 title (h == 1 ? "f_e" : sprintf("%d f_e", h)), \
             fa using "t_s":(sel(v, column(pass == 1 ? "carried_U_Hz" : "carried_Y_Hz"))) with lines lw 5 lc rgb "#404040" \
                 title "carried (1 %)", \
             fc using "t_s":(sel(v, isfield(fld) && strcol("carried") eq "yes" ? column("f_Hz") : NaN)) \
                 with points pt 6 ps 1.8 lw 2 lc "red" title "crossing (resonance)", \
             fc using "t_s":(sel(v, isfield(fld) && strcol("carried") eq "no" ? column("f_Hz") : NaN)) \
                 with points pt 7 ps 1.2 lc "red" title "crossing, not carried"
    } else {
        plot for [ik = 0:nv * nf - 1] fa using "t_s":(sel(real(word(vmax, ik / nf + 1)), \
                 column(pass == 1 ? cU(ik % nf + 1) : cY(ik % nf + 1)))) \
                 with lines lw 1.8 lc (ik / nf + 1) title (ik % nf == 0 ? "V_{max} = ".word(vmax, ik / nf + 1)." m/s" : ""), \
             for [i = 1:nv] fa using "t_s":(sel(real(word(vmax, i)), column(cH(1)))) with lines dt 2 lw 1.8 lc i \
                 title "f_e at ".word(vmax, i), \
             for [i = 1:nv] fc using "t_s":(sel(real(word(vmax, i)), isfield(fld) && column("harmonic") == 1 ? column("f_Hz") : NaN)) \
                 with points pt 6 ps 1.8 lw 2 lc i notitle
    }
}
unset multiplot
