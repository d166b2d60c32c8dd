# Figure 2: the Mittag-Leffler tau (open symbols, left, log) and alpha (filled,
# right) against xi^(1/2), xi in percent, for grains A and B, with the power
# laws tau = K xi^(-gamma/2) (Eq. 9, xi in %) as straight lines on the log axes.
# Blocks: 0 A table, 1 B table (xi_percent tau tau_error alpha alpha_error:
# bootstrap errors where the scale makes them), 2 A power-law curve, 3 B
# power-law curve (xi_percent tau). gA, gB: fitted gamma.
# alpha = 1 held fixed (the exponential law) has no error: drawn without a bar.
load 'figures/style.gp'
plotting = "set logscale xy; set xlabel '{/Symbol x}^{1/2} ({/Symbol x} in %)'; set ylabel '{/Symbol t} (taps)'; \
  set y2label '{/Symbol a}'; set y2tics; set y2range [0:1.05]; set key bottom left; \
  set xrange [0.25:2.5]; set xtics (0.3, 0.5, 0.7, 1, 1.5, 2); \
  plot data index 0 using (sqrt($1)):2:3 with yerrorbars ls 1 pt 6 ps 1.5 title '{/Symbol t}, grains A', \
       data index 1 using (sqrt($1)):2:3 with yerrorbars ls 2 pt 4 ps 1.5 title '{/Symbol t}, grains B', \
       data index 2 using (sqrt($1)):2 with lines ls 1 title sprintf('A: {/Symbol g} = %.2f', gA), \
       data index 3 using (sqrt($1)):2 with lines ls 2 title sprintf('B: {/Symbol g} = %.2f', gB), \
       data index 0 using (sqrt($1)):4:(valid(5) ? $5 : 0) axes x1y2 with yerrorbars ls 1 pt 7 ps 1.5 title '{/Symbol a}, grains A', \
       data index 1 using (sqrt($1)):4:(valid(5) ? $5 : 0) axes x1y2 with yerrorbars ls 2 pt 5 ps 1.5 title '{/Symbol a}, grains B'"
load 'figures/render.gp'
