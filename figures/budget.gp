# The uncertainty budget as tornado charts: one panel per headline number,
# a bar per choice the study leaves open, its length the shift of the number
# (variant - base) and its whisker the paired bootstrap error of that shift.
# The grey band: the number's own bootstrap error, which a shift must exceed
# to matter.
# data: one block per number, rows: choice, shift, shift_error, own error (TSV);
# names: the numbers' names, one a line, in the order of the blocks.
load 'figures/style.gp'
set datafile separator tab
n = int(system("wc -l < '".names."'"))
name(k) = system(sprintf("sed -n '%dp' '%s'", k, names))
rows = (n + 1) / 2
# each panel as high as its longest column of bars needs (22 px a bar, 150 px
# of title and axis), the gaps between panels fixed in pixels
bars = 1
do for [k = 1:n] { stats data index (k - 1) using 2 nooutput; bars = STATS_records > bars ? STATS_records : bars }
height = rows * (22 * bars + 150)
wide = 1
tall = height / 700.0
set style fill solid 0.5 border
unset key
unset grid; set grid xtics lc rgb '#dddddd'
set ytics scale 0 font ',10' noenhanced
set xtics font ',10'
plotting = sprintf("set multiplot layout rows,2 margins 0.17,0.98,%g,%g spacing 0.22,%g; ", \
  60.0 / height, 1 - 40.0 / height, 130.0 / height) . "\
  do for [k = 1:n] { \
    set title name(k) font ',12' noenhanced; set xlabel 'shift (variant - base)' font ',10'; \
    set yrange [-0.7:*] reverse; \
    plot data index (k - 1) using (0):0:(-$4):4:($0 - 0.5):($0 + 0.5) with boxxyerror fc rgb '#dddddd' fs solid 1 noborder, \
         '' index (k - 1) using (0):0:(0):2:($0 - 0.35):($0 + 0.35):ytic(1) with boxxyerror ls 1, \
         '' index (k - 1) using 2:0:3 with xerrorbars ls 7 pt 7 ps 0.6 \
  }; \
  unset multiplot"
load 'figures/render.gp'
