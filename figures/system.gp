# Beyond the study's system: (a) the mean rho(t) of grains A at 3 % as equal
# disks between walls on a flat floor (the study's), a 50:50 mixture of
# diameters 1 : 1.4, periodic sides and a rough floor (bands: standard error
# over runs); (b)-(d) the last packing of the three new systems, disks
# coloured by species (light: the first, dark: the second), the rough floor's
# fixed disks in grey; dashed lines mark the periodic seam.
# Called with: data (system.tsv), out. Blocks: 0-3 mean rho of the four,
# 4-6 the packings (x y radius species, L) of the mixture, periodic, rough.
load 'figures/style.gp'
names = "'equal disks, walls, flat floor' 'mixture 1 : 1.4' 'periodic sides' 'rough floor'"
x0 = 0; x1 = 1  # the box (its width is 1 L in every scene of data/system)
packing(k, title) = sprintf("set title '%s'; set size ratio -1; set xrange [x0:x1]; set yrange [0:*]; \
  set xlabel 'x (L)'; set ylabel 'y (L)'; unset key; \
  plot data index %d using 1:2:3:($4 < 0 ? 2 : $4 == 0 ? 0 : 1) with circles lc palette fs solid 1 border rgb '#555555' notitle", \
  title, k)
plotting = "set multiplot layout 2,2; \
  set title '(a) {/Symbol r}(t), grains A, {/Symbol x} = 3 %'; set xlabel 't (taps)'; set ylabel '{/Symbol r}(t)'; \
  set key top left; set autoscale; \
  plot for [i=0:3] data index i using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.2 ls i+1 notitle, \
       for [i=0:3] data index i using 1:2 with lines ls i+1 title word(names, i+1); \
  set palette defined (0 '#c8d8f0', 1 '#6a51a3', 2 '#888888'); set cbrange [0:2]; unset colorbox; \
  eval packing(4, '(b) mixture 1 : 1.4, last tap'); \
  set arrow 1 from x0, graph 0 to x0, graph 1 nohead dt 2 lc rgb '#d95f02'; \
  set arrow 2 from x1, graph 0 to x1, graph 1 nohead dt 2 lc rgb '#d95f02'; \
  eval packing(5, '(c) periodic sides (dashed: the seam), last tap'); unset arrow 1; unset arrow 2; \
  eval packing(6, '(d) rough floor, last tap'); unset multiplot"
wide = 1
tall = 1.4
load 'figures/render.gp'
