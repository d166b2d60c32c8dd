# Figure 5 (and 10): connectivity numbers <N_c^(p)>(t), p = 1..6: the fraction
# of bulk disks with p contacts (mean over runs). Columns: tap, then for each
# p its mean and standard error. `title` names the case; `marks` (optional)
# holds gnuplot commands run before plotting (fig 10's state lines).
load 'figures/style.gp'
marks = exists("marks") ? marks : ""
plotting = "set xlabel 't (taps)'; set ylabel '<N_c^{(p)}>'; set key outside right title 'p'; set title title; " . \
  marks . "; plot for [p=1:6] data using 1:(column(2*p)) with lines ls p title sprintf('%d', p)"
load 'figures/render.gp'
