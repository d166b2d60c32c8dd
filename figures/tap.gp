# One tap filmed: the disks of a pile every fixed span of simulated time of
# one tap's settling, from the kick to rest, as an animated GIF (light: the
# first species, dark: the second, grey: a rough floor's fixed disks).
# Called with: data (the frames, runinfo --frames: one block a frame, rows
# x y radius species t), out, what (the pile, for the title).
stats data using 1 nooutput
frames = STATS_blocks
set terminal gif animate delay 5 loop 0 size 1000,440 font 'DejaVu Sans,13'
set output out.'.gif'
set size ratio -1
set xrange [0:1]
set yrange [0:0.45]
set xlabel 'x (L)'
set ylabel 'y (L)'
unset key
set palette defined (0 '#c8d8f0', 1 '#6a51a3', 2 '#888888')
set cbrange [0:2]
unset colorbox
do for [k = 0:frames - 1] {
  stats [*:*][*:*] data index k using 5 nooutput
  set title sprintf("%s: t = %.2f sqrt(L/g) after the kick%s", what, STATS_min, k == frames - 1 ? " (at rest)" : "")
  plot data index k using 1:2:3:($4 < 0 ? 2 : $4 == 0 ? 0 : 1) with circles lc palette fs solid 1 border rgb '#555555'
}
set output
