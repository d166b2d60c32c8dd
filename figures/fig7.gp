# Figure 7: steady-state distribution of the Delaunay free volume P(v) (bulk
# triangle counts per bin, normalized by their maximum) for grains A at the
# intensities in `labels`; arrows at the hexagonal and square values.
# Inset: the tail constant v0_pore of P(v) ~ exp(-v/v0_pore) against xi^(1/2).
# Blocks 0-3: histograms (v_lo count count_sem rows); block 4: xi v0 sem rows.
load 'figures/style.gp'
# bin: the bin width of the pore histograms (the make rule gives it: FREE_VOLUME_BIN_WIDTH)
do for [i=0:3] { stats data index i using 2 nooutput; eval sprintf("m%d = STATS_max", i) }
peak(i) = i == 0 ? m0 : i == 1 ? m1 : i == 2 ? m2 : m3
plotting = "set multiplot; set origin 0,0; set size 1,1; set xrange [0:0.6]; set yrange [0:1.15]; \
  set xlabel 'v'; set ylabel 'P(v) / P_{max}'; set key at graph 0.98, graph 0.45 title 'grains A, {/Symbol x} ='; \
  set arrow 1 from v_hex, 1.12 to v_hex, 1.02 head filled lc rgb '#444444'; \
  set arrow 2 from v_square, 1.12 to v_square, 1.02 head filled lc rgb '#444444'; \
  plot for [i=0:3] data index i using ($1 + bin/2):($2/peak(i)) with lines ls i+1 title word(labels, i+1).' %'; \
  unset arrow 1; unset arrow 2; \
  set origin 0.55,0.58; set size 0.42,0.38; unset key; set xrange [*:*]; set yrange [*:*]; \
  set object 1 rect from graph 0,0 to graph 1,1 behind fc rgb 'white' fs solid noborder; \
  set xlabel '{/Symbol x}^{1/2}' offset 0,0.5; set ylabel 'v_0^{pore}' offset 2,0; \
  plot data index 4 using (sqrt($1)):2:3 with yerrorlines ls 7 pt 7; unset object 1; unset multiplot"
load 'figures/render.gp'
