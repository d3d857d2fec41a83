# Work-precision diagram of `hoistdyn compare --work-precision --csv FILE`: the worst
# channel's relative L2 error against the CPU time, log-log, one curve per backend spec
# (each point one step of the ladder).
#   gnuplot -e "csv='wp.csv'; out='wp.png'" scripts/plot_work_precision.gp
if (!exists("csv")) csv = 'work_precision.csv'
if (!exists("out")) out = 'work_precision.png'
if (!exists("title")) title = 'work-precision'
set terminal pngcairo size 1100,750 noenhanced font ',10'
set output out
set datafile separator comma
set logscale xy
set grid
set key outside right
set xlabel 'CPU time of the run [s]'
set ylabel 'largest relative L2 error over the channels [%]'
set title title
specs = system(sprintf("tail -n +2 '%s' | cut -d'\"' -f2 | uniq | tr ' ' '_' | tr '\\n' ' '", csv))
# 8 colours, then dashed: every curve its own colour, dash and point type
plot for [i=1:words(specs)] csv using (strcol(1) eq word(specs, i) ? $3 : NaN):(100 * $6) skip 1 \
     with linespoints lc ((i - 1) % 8 + 1) dt 1 + (i - 1) / 8 pt i lw 1.5 title word(specs, i)
