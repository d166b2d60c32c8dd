# Figure 11: P(v) of the equal-density states A1 (circles: the 0.5 % -> 3 %
# runs at t_w, tap a1) and A2 (squares: the constant-3 % runs at tap a2), each
# normalized by its maximum; arrows at the lattice values.
load 'figures/style.gp'
# bin: the bin width of the pore histograms (the make rule gives it: FREE_VOLUME_BIN_WIDTH)
stats data index 0 using 2 nooutput; p1 = STATS_max
stats data index 1 using 2 nooutput; p2 = STATS_max
plotting = "set xrange [0:0.6]; set yrange [0:1.15]; set xlabel 'v'; set ylabel 'P(v) / P_{max}'; \
  set arrow 1 from v_hex, 1.12 to v_hex, 1.02 head filled lc rgb '#444444'; \
  set arrow 2 from v_square, 1.12 to v_square, 1.02 head filled lc rgb '#444444'; set key top right; \
  plot data index 0 using ($1 + bin/2):($2/p1) with linespoints ls 1 pt 6 ps 0.8 title 'A1 (switched, t = '.a1.')', \
       data index 1 using ($1 + bin/2):($2/p2) with linespoints ls 2 pt 4 ps 0.8 title 'A2 (constant 3 %, t = '.a2.')'"
load 'figures/render.gp'
