# Figure 8: P(v) of grains A at 3 % at the taps in `labels` (mean over runs,
# normalized by the maximum), arrows at the lattice values; inset v0_pore(t).
# Blocks 0 .. n-1: histograms; block n: tap v0 v0_sem rows.
load 'figures/style.gp'
# bin: the bin width of the pore histograms (the make rule gives it: FREE_VOLUME_BIN_WIDTH)
n = words(labels)
array peak[n]
do for [i=0:n-1] { stats data index i using 2 nooutput; peak[i+1] = STATS_max }
plotting = "set multiplot; set origin 0,0; set size 1,1; set xrange [0:0.6]; set yrange [0:1.15]; \
  set xlabel 'v'; set ylabel 'P(v) / P_{max}'; set key at graph 0.98, graph 0.45 title 'grains A, 3 %, t ='; \
  set arrow 1 from v_hex, 1.12 to v_hex, 1.02 head filled lc rgb '#444444'; \
  set arrow 2 from v_square, 1.12 to v_square, 1.02 head filled lc rgb '#444444'; \
  plot for [i=0:n-1] data index i using ($1 + bin/2):($2/peak[i+1]) with lines ls i+1 title word(labels, i+1); \
  unset arrow 1; unset arrow 2; \
  set origin 0.55,0.58; set size 0.42,0.38; unset key; set xrange [*:*]; set yrange [*:*]; \
  set object 1 rect from graph 0,0 to graph 1,1 behind fc rgb 'white' fs solid noborder; \
  set xlabel 't (taps)' offset 0,0.5; set ylabel 'v_0^{pore}' offset 2,0; \
  plot data index n using 1:2:3 with yerrorlines ls 7 pt 7 ps 0.5; unset object 1; unset multiplot"
load 'figures/render.gp'
