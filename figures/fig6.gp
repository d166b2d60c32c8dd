# Figure 6: one arch of grains A at 0.1 % followed through a window at the
# taps in `taps` (four panels). Disks drawn (the followed arch filled, other
# arch members shaded), mutually stable disks joined by segments, the followed
# arch's position at the previous and next snapshot as dashed lines.
# Blocks per panel k: 4k disks, 4k+1 arch segments, 4k+2 previous, 4k+3 next.
load 'figures/style.gp'
stats data index 0 using 1:2 nooutput
x0 = STATS_min_x; x1 = STATS_max_x; y0 = STATS_min_y; y1 = STATS_max_y
panel(k) = sprintf("set title 't = %s'; plot \
  data index %d using 1:2:3:($4 > 0 ? 2 : ($5 > 0 ? 1 : 0)) with circles lc palette fs solid 1 border rgb '#555555' notitle, \
  data index %d using 1:2:3:4 with vectors nohead lc rgb '#000000' lw 2 notitle, \
  data index %d using 1:2:3:4 with vectors nohead lc rgb '#d95f02' lw 2 dt 2 notitle, \
  data index %d using 1:2:3:4 with vectors nohead lc rgb '#1b9e77' lw 2 dt 2 notitle", \
  word(taps, k+1), 4*k, 4*k+1, 4*k+2, 4*k+3)
plotting = "set multiplot layout 2,2; set size ratio -1; unset key; set xrange [x0:x1]; set yrange [y0:y1]; \
  set xtics 0.05; set ytics 0.05; set xlabel 'x (L)'; set ylabel 'y (L)'; \
  set palette defined (0 '#ffffff', 1 '#c8d8f0', 2 '#9e9ac8'); set cbrange [0:2]; unset colorbox; \
  eval panel(0); eval panel(1); eval panel(2); eval panel(3); unset multiplot"
load 'figures/render.gp'
