# Error against run time: the relative errors of tau and rho_inf of the
# Mittag-Leffler fit to the first n runs of one scene, against the CPU seconds
# those runs cost (labels: n): solid, the errors from the covariance; dashed,
# from the bootstrap over runs. The filled points with bars: the measured
# error of a fit of `setruns` runs, the spread of the fits of disjoint sets of
# that many runs (coverage table), at the CPU time of the first such set.
# Dotted: the 1/sqrt(CPU) of averaging.
# data columns: runs cpu_seconds tau tau_error tau_bootstrap_error rho_inf
# rho_inf_error rho_inf_bootstrap_error; coverage: fit coverage's table.
load 'figures/style.gp'
set datafile separator tab
stats data using 2:($4/$3) nooutput
c0 = STATS_min_x; e0 = STATS_max_y
# the CPU time of the first `setruns` runs (where the measured errors are drawn)
stats data using ($1 == setruns ? $2 : NaN) nooutput
setcpu = STATS_records > 0 ? STATS_max : NaN
# the measured relative error of parameter p of scene: spread / reference, with its error (coverage columns 6-8)
is(p) = strcol(1) eq scene && strcol(2) eq p
plotting = "set logscale xy; set xlabel 'CPU time of the runs fitted (s)'; set ylabel 'relative error'; \
  set key top right; set title 'scene '.scene; \
  plot data using 2:($4/$3) with linespoints ls 1 pt 7 title '{/Symbol t}, covariance', \
       data using 2:($5/$3) with linespoints ls 1 dt 2 pt 6 title '{/Symbol t}, bootstrap', \
       data using 2:($4/$3):1 with labels offset 0,1 notitle, \
       data using 2:($7/$6) with linespoints ls 2 pt 5 title '{/Symbol r}_{/Symbol \245}, covariance', \
       data using 2:($8/$6) with linespoints ls 2 dt 2 pt 4 title '{/Symbol r}_{/Symbol \245}, bootstrap', \
       coverage using (setcpu):(is('tau') ? $7/$6 : NaN):($8/$6) skip 1 with yerrorbars ls 1 pt 9 ps 2 \
         title sprintf('{/Symbol t}, spread of %d-run fits', setruns), \
       coverage using (setcpu):(is('rho_inf') ? $7/$6 : NaN):($8/$6) skip 1 with yerrorbars ls 2 pt 11 ps 2 \
         title sprintf('{/Symbol r}_{/Symbol \245}, spread of %d-run fits', setruns), \
       e0 * sqrt(c0 / x) with lines ls 7 dt 3 title '{/Symbol \265} 1/{/Symbol \326}CPU'"
load 'figures/render.gp'
