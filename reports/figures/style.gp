# Shared look of the report's figures: journal-like fonts, line styles per B-spline order, both PNG and SVG.
set datafile separator comma
set datafile columnheaders
set encoding utf8
set border lw 1.2
set tics nomirror out scale 0.7
set key box opaque samplen 2.5 spacing 1.1
set grid lc rgb '#dddddd' lw 0.8
# q = 1, 2, 3 (and more): dashed, solid, dash-dot as in the paper's Fig. 4
set linetype 1 lc rgb '#1b6ca8' lw 2.0 dt 2
set linetype 2 lc rgb '#c0392b' lw 2.0 dt 1
set linetype 3 lc rgb '#27ae60' lw 2.0 dt 4
set linetype 4 lc rgb '#8e44ad' lw 2.0 dt 5
set linetype 5 lc rgb '#d35400' lw 2.0 dt 3
set linetype 6 lc rgb '#555555' lw 1.6 dt 2  # another solver (peers), first series
set linetype 7 lc rgb '#999999' lw 1.6 dt 3  # another solver, second series
set linetype 8 lc rgb '#333333' lw 1.6 dt 4  # another solver, third series
# experiment: black / grey points
exp1 = "pt 6 ps 0.55 lc rgb '#000000'"
exp2 = "pt 4 ps 0.45 lc rgb '#888888'"
# terminal(fmt, w, h): PNG (pngcairo) or SVG of the same figure
terminal(fmt, w, h) = (fmt eq "png") ? \
  sprintf("set terminal pngcairo enhanced font 'DejaVu Sans,11' size %d,%d", w, h) : \
  sprintf("set terminal svg enhanced font 'DejaVu Sans,11' size %d,%d dynamic background '#ffffff'", w, h)
