# Plot of bench_scale's CSV (README "Cost model"):
#   gnuplot -e "csv='out/scale.csv'; png='docs/images/scale.png'" bench/planner/plot_scale.gp
# Left: plan wall time per route move against N (lazy vs eager); right: macro cells built.
if (!exists("csv")) csv = 'out/scale.csv'
if (!exists("png")) png = 'docs/images/scale.png'
set datafile separator ','
set terminal pngcairo size 1200,480 font 'DejaVu Sans,11'
set output png
set multiplot layout 1,2
set logscale x
set logscale y
set grid
set key top left
set xlabel 'N (N x N macro cells of 800 m)'
set xtics (20, 50, 100, 200, 500, 1000)
set xrange [15:1300]
set ylabel 'plan wall time per route move (ms)'
set title 'Time per route move'
plot csv using ($1):(strcol(4) eq 'lazy' ? $12 : 1/0) with points pt 7 ps 1.2 title 'lazy (--policy route)', \
     csv using ($1):(strcol(4) eq 'eager' ? $12 : 1/0) with points pt 5 ps 1.2 title 'eager (every cell built)', \
     csv using ($1):(strcol(4) eq 'today' ? $12 : 1/0) with points pt 9 ps 1.2 title "today's default (eager, energy, full policy)"
set ylabel 'macro cells'
set title 'Cells built vs grid cells'
plot csv using ($1):(strcol(4) eq 'lazy' ? $8 : 1/0) with points pt 7 ps 1.2 title 'built (lazy)', \
     csv using ($1):(strcol(4) eq 'lazy' ? $2 : 1/0) with points pt 4 ps 1.5 title 'grid cells (eager builds all)', \
     csv using ($1):(strcol(4) eq 'lazy' ? $7 : 1/0) with points pt 6 ps 1.2 title 'route moves'
unset multiplot
