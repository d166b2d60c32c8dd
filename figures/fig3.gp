# Figure 3: mobility mu(t) (dotted, right axis) and rho(t) (solid, left) for
# grains A at (a) 0.5 % and (b) 3 %, with the Mittag-Leffler fit of rho
# (dashed) and mu(t) of Eq. 13 with the fitted tau, alpha and k (solid).
# Blocks per panel p = 0, 1: 4p mean rho, 4p+1 its fit, 4p+2 mean mu, 4p+3 Eq. 13.
load 'figures/style.gp'
wide = 1
panel(p, name) = sprintf("set title '%s'; plot data index %d using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.25 ls 1 notitle, \
  data index %d using 1:2 with lines ls 1 title '{/Symbol r}(t)', \
  data index %d using 1:2 with lines ls 7 dt 2 title 'Eq. 6 fit', \
  data index %d using 1:2 axes x1y2 with points ls 2 pt 7 ps 0.4 title '{/Symbol m}(t)', \
  data index %d using 1:2 axes x1y2 with lines ls 2 title 'Eq. 13'", name, 4*p, 4*p, 4*p+1, 4*p+2, 4*p+3)
plotting = "set multiplot layout 1,2; set xlabel 't (taps)'; set ylabel '{/Symbol r}(t)'; \
  set y2label '{/Symbol m}(t) (d per tap)'; set y2tics; set key center right; \
  eval panel(0, '(a) grains A, {/Symbol x} = 0.5 %'); eval panel(1, '(b) grains A, {/Symbol x} = 3 %'); \
  unset multiplot"
load 'figures/render.gp'
