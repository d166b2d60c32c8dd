# Figure 4: the mean coordination number <N_c>(t) of the bulk disks, grains A
# at 3 %, for the contact cut-offs in `labels` (one block each, mean over runs
# with its standard error as a band).
load 'figures/style.gp'
plotting = "set xlabel 't (taps)'; set ylabel '<N_c>'; set key bottom right title 'd_c ='; \
  plot for [i=0:2] data index i using 1:($2-$3):($2+$3) with filledcurves fs transparent solid 0.25 ls i+1 notitle, \
       for [i=0:2] data index i using 1:2 with lines ls i+1 title word(labels, i+1).' d'"
load 'figures/render.gp'
