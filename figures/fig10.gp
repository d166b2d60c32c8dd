# Figure 10: connectivity numbers for the switch 0.5 % -> 3 % at t_w = 30
# (d_c = 1.02 d), thin vertical lines at the equal-density states A1 (t = 30)
# and A2 (the tap at which the constant-3 % runs reach the density of A1).
marks = sprintf("set arrow 1 from 30, graph 0 to 30, graph 1 nohead lc rgb '#444444' lw 1; \
  set label 1 'A1' at 30, graph 0.96 offset 0.5,0; \
  set arrow 2 from %g, graph 0 to %g, graph 1 nohead lc rgb '#444444' lw 1 dt 2; \
  set label 2 'A2' at %g, graph 0.96 offset 0.5,0", a2, a2, a2)
load 'figures/fig5.gp'
