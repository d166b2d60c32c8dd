# Shared look of the figures: loaded by every figure script after it has set
# `out` (output path without extension). Each script then puts its plot
# commands in the string `plotting` and loads figures/render.gp, which runs
# them once per terminal: PNG for the web, PDF for print.
set encoding utf8
set style line 1 lc rgb '#1b9e77' lw 2
set style line 2 lc rgb '#d95f02' lw 2
set style line 3 lc rgb '#7570b3' lw 2
set style line 4 lc rgb '#e7298a' lw 2
set style line 5 lc rgb '#66a61e' lw 2
set style line 6 lc rgb '#a6761d' lw 2
set style line 7 lc rgb '#444444' lw 2
set key box opaque samplen 3 spacing 1.1
set grid lc rgb '#dddddd'
set tics nomirror
set border 3
# Lattice values of the Delaunay free volume (paper/model.md): hexagonal and square cells.
v_hex = sqrt(3.0) / pi - 0.5
v_square = 2.0 / pi - 0.5
