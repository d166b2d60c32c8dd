# Figure 1: rho(t) for grains A at five intensities, each with its
# Mittag-Leffler fit (Eq. 6, dashed). Inset: the normalized packing fraction
# rho~(t) = (rho - rho_0)/(rho_inf - rho_0) for A (solid) and B (dashed) at 3 %.
# Called with: data (fig1.tsv), out, labels (the five xi in %), and the fitted
# rinfA, r0A, rinfB, r0B of the 3 % runs (NaN where a fit failed).
# Blocks of data: 0-4 mean rho of A per xi (bands: standard error over runs), 5-9 their
# fits, 10 mean rho of B at 3 %.
load 'figures/style.gp'
plotting = "set multiplot; \
  set origin 0,0; set size 1,1; \
  set xlabel 't (taps)'; set ylabel '{/Symbol r}(t)'; set key top right title 'grains A, {/Symbol x} ='; \
  plot for [i=0:4] data index i using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.25 ls i+1 notitle, \
       for [i=0:4] data index i using 1:2 with lines ls i+1 title word(labels, i+1).' %', \
       for [i=0:4] data index i+5 using 1:2 with lines ls 7 dt 2 lw 1.5 notitle; \
  set origin 0.56,0.12; set size 0.42,0.4; unset key; set xlabel 't (taps)' offset 0,0.5; set ylabel 'normalized {/Symbol r}' offset 2,0; set xtics autofreq; set mxtics; set yrange [-0.1:1.2]; \
  set object 1 rect from graph 0,0 to graph 1,1 behind fc rgb 'white' fs solid noborder; \
  set label 1 'A (solid), B (dashed) at 3 %' at graph 0.05,0.92; \
  plot data index 3 using 1:(($2 - r0A)/(rinfA - r0A)) with lines ls 4, \
       data index 10 using 1:(($2 - r0B)/(rinfB - r0B)) with lines ls 7 dt 2; \
  unset object 1; unset label 1; unset multiplot"
load 'figures/render.gp'
