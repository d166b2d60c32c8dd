# Error against run time: the relative standard errors of tau and rho_inf of
# the Mittag-Leffler fit to the first n runs of one scene, against the CPU
# seconds those runs cost (labels: n). Dashed: the 1/sqrt(CPU) of averaging.
# Columns: runs cpu_seconds tau tau_error rho_inf rho_inf_error.
load 'figures/style.gp'
stats data using 2:($4/$3) nooutput
c0 = STATS_min_x; e0 = STATS_max_y
plotting = "set logscale xy; set xlabel 'CPU time of the runs fitted (s)'; set ylabel 'relative standard error'; \
  set key top right; set title 'scene '.scene; \
  plot data using 2:($4/$3) with linespoints ls 1 pt 7 title '{/Symbol t}', \
       data using 2:($4/$3):1 with labels offset 0,1 notitle, \
       data using 2:($6/$5) with linespoints ls 2 pt 5 title '{/Symbol r}_{/Symbol \245}', \
       e0 * sqrt(c0 / x) with lines ls 7 dt 2 title '{/Symbol \265} 1/{/Symbol \326}CPU'"
load 'figures/render.gp'
