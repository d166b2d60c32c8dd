# Work-precision of E_alpha(z): data from tests/fit/fit_bench (make bench-fit).
#   gnuplot -e "out='mlf_work_precision.png'" figures/mlf_work_precision.gp
if (!exists("out")) out = 'mlf_work_precision.png'
if (!exists("data")) data = 'figures/mlf_work_precision.tsv'
set terminal pngcairo size 900,600 font ",12"
set output out
set datafile separator "\t"
set logscale xy
set format y "10^{%L}"
set xlabel "run time per evaluation [ns] (one core; fit workload alpha = 0.6, z = -(t/30)^{0.6}, t = 1..1000)"
set ylabel "max relative error vs MPFR table (beta = 1, -z <= 10^4)"
set yrange [1e-16:1e4]
set grid
set key center right
set title "Mittag-Leffler E_{alpha}(z): work-precision"
# The series overflows (error recorded as 1e300): drawn at the top edge.
plot data skip 3 using (strcol(1) eq "ours" ? $4 : 1/0):3 with linespoints pt 7 lw 2 title "ours (contour + fallbacks), tolerance 10^{-3}..10^{-15}", \
     data skip 3 using (strcol(1) eq "ours" ? $4 : 1/0):3:(sprintf("%.0e", $2)) with labels offset 0,1 notitle, \
     data skip 3 using (strcol(1) eq "series" ? $4 : 1/0):($3 > 1e4 ? 5e3 : $3) with points pt 9 ps 2 title "plain power series (overflows: error >= 1)"
