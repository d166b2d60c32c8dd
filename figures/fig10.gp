# Figure 10: connectivity numbers for the switch 0.5 % -> 3 % at t_w
# (d_c = 1.02 d), thin vertical lines at the equal-density states A1 (tap a1
# = t_w) and A2 (tap a2, where the constant-3 % runs reach the density of A1),
# each labelled on the side away from the other.
side(me, other) = me < other ? "right offset -0.5,0" : "left offset 0.5,0"
marks = sprintf("set arrow 1 from %g, graph 0 to %g, graph 1 nohead lc rgb '#444444' lw 1; \
  set label 1 'A1' at %g, graph 0.96 %s; \
  set arrow 2 from %g, graph 0 to %g, graph 1 nohead lc rgb '#444444' lw 1 dt 2; \
  set label 2 'A2' at %g, graph 0.96 %s", a1, a1, a1, side(a1, a2), a2, a2, a2, side(a2, a1))
load 'figures/fig5.gp'
