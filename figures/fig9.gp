# Figure 9: rho(t) when xi switches at t_w (twa, twb: the make rule gives
# them from the scenes), (a) 3 % -> 0.5 %, (b)
# 0.5 % -> 3 %, beside the constant-intensity curves (means over runs), with
# the equal-density states A1 (switched runs at t_w) and A2 (the constant-xi_2
# runs at the tap where they reach that density) marked; t on a log axis, so
# that the first taps around the switch, where the memory shows, are not
# squeezed against the axis.
# Blocks: 0 switch 3->0.5, 1 constant 3 %, 2 constant 0.5 %, 3 states (a),
# 4 switch 0.5->3, 5 states (b); states: state tap rho. Band: standard error over runs.
load 'figures/style.gp'
wide = 1
# The two states sit at one density, often a few taps apart: the earlier
# one is labelled on its left, the later on its right (a state the runs do
# not reach, as at the smoke scale, is not drawn).
side(me, other) = me < other ? -2.2 : 2.2
panel(sw, first, second, states, tw, name) = sprintf("set title '%s at t_w = %d'; set arrow 1 from %d, graph 0 to %d, graph 1 nohead lc rgb '#999999' dt 3; \
  stats data index %d every ::1::1 using 2 nooutput prefix 'A1'; stats data index %d every ::2::2 using 2 nooutput prefix 'A2'; \
  t1 = exists('A1_max') ? A1_max : 0; t2 = exists('A2_max') ? A2_max : 0; \
  plot data index %d using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.2 ls 7 notitle, \
       data index %d using 1:2 with lines ls 7 lw 2.5 title 'switched', \
       data index 1 using 1:2 with lines ls 1 dt 2 title 'constant 3 %%', \
       data index 2 using 1:2 with lines ls 2 dt 2 title 'constant 0.5 %%', \
       data index %d every ::1::1 using 2:3:1 with labels point pt 7 ps 1.5 offset side(t1, t2),0 notitle, \
       data index %d every ::2::2 using 2:3:1 with labels point pt 5 ps 1.5 offset side(t2, t1),0 notitle", \
  name, tw, tw, tw, states, states, sw, sw, states, states)
plotting = "set multiplot layout 1,2; set logscale x; set xrange [1:*]; set xlabel 't (taps)'; set ylabel '{/Symbol r}(t)'; set key bottom right; \
  eval panel(0, 1, 2, 3, twa, '(a) 3 % {/Symbol \256} 0.5 %'); \
  eval panel(4, 2, 1, 5, twb, '(b) 0.5 % {/Symbol \256} 3 %'); unset multiplot"
load 'figures/render.gp'
