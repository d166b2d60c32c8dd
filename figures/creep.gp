# The slow creep: per scene (the words of `scenes`) five blocks of
# collect --mean output: rho; the ordered share and |mean psi6| of the floor
# band, the wall bands and the bulk; the share of bulk disks with six
# contacts within 1.04 d. Left: rho(t); middle: the ordered share by region
# (solid) and the bulk's |mean psi6| (dashed); right: n6. Log t (t + 1).
load 'figures/style.gp'
set datafile separator tab
wide = 1
n = words(scenes)
b(s, k) = 5 * (s - 1) + k
set logscale x
set xlabel 't + 1 (taps)'
set key bottom right font ',10'
plotting = "set multiplot layout 1,3; \
  set ylabel '{/Symbol r}'; \
  plot for [s = 1:n] data index b(s, 0) using ($1 + 1):2 with lines ls s title word(scenes, s); \
  set ylabel 'share of disks with |{/Symbol y}_6| >= 0.7; bulk |<{/Symbol y}_6>|'; set yrange [0:1]; \
  plot for [s = 1:n] data index b(s, 1) using ($1 + 1):2 with lines ls s dt 3 title word(scenes, s).' floor', \
       for [s = 1:n] data index b(s, 2) using ($1 + 1):2 with lines ls s dt 4 title word(scenes, s).' walls', \
       for [s = 1:n] data index b(s, 3) using ($1 + 1):2 with lines ls s title word(scenes, s).' bulk', \
       for [s = 1:n] data index b(s, 3) using ($1 + 1):4 with lines ls s dt 2 title word(scenes, s).' bulk |<{/Symbol y}_6>|'; \
  set autoscale y; set ylabel 'bulk disks with 6 contacts (d_c = 1.04 d)'; \
  plot for [s = 1:n] data index b(s, 4) using ($1 + 1):2 with lines ls s title word(scenes, s); \
  unset multiplot"
load 'figures/render.gp'
