# Fig. 4 of the paper: surge-front position L* against T* for each order, with the experiment.
# gnuplot -e "dir='reports/figures'; runs='DIR1 DIR2 DIR3'; orders='1 2 3'; ref='reference_data/lobovsky2014_h300'; out='fig4'" fig4_front.gp
# Optional unc='front_uncertainty.csv' (order,cell_m,T_star,L_star,dT,dL; wcbsmpm-report --figure-data): the grid
# study's ±U of the finest grid, bars at T* = 1, 1.5, 2 and on the arrival at the wall (give it only for that Δ).
# Optional ref_u: the experiment's digitisation uncertainty in L*, drawn as a band about its points (default 0.01,
# validation/tolerances.hpp front_rms; wcbsmpm-report's caption states the same number).
# Optional peers='DIR1 DIR2' and peer_names='NAME1 NAME2' (one word each): other solvers' run-format folders at this Δ
# (docs/run_format.md), drawn dashed in grey tones; they release the column at once (no gate).
load dir.'/style.gp'
if (!exists("ref_u")) ref_u = 0.01
peer_plot = ''
if (exists("peers")) peer_plot = ", for [i=1:words(peers)] word(peers, i).'/probes.csv' using 'T_star':'L_star' " . \
  "with lines lt (5 + i) title word(peer_names, i).' (no gate)'"
bars = ''
if (exists("unc")) bars = ", for [i=1:words(orders)] unc using 'T_star':(column('order') == word(orders, i) + 0 ? " . \
  "column('L_star') : NaN):'dT':'dL' with xyerrorbars lt word(orders, i) + 0 lw 1.5 pt 7 ps 0.7 " . \
  "title (i == 1 ? '±U, grid study' : '')"
set xlabel 'T* = t (g/h_0)^{1/2}'
set ylabel 'L* = L/h_0'
set xrange [0:3.2]
set yrange [1.8:5.6]
set key top left
set arrow 1 from graph 0, first 1.61/0.3 to graph 1, first 1.61/0.3 nohead dt 3 lc rgb '#777777'
set label 1 'right wall, L* = 5.37' at graph 0.62, first 1.61/0.3 + 0.1 tc rgb '#555555'
do for [fmt in "png svg"] {
  eval terminal(fmt, 760, 500)
  set output out.'.'.fmt
  plot ref.'/surge_front.csv' using "T_star":(column("L_star") - ref_u):(column("L_star") + ref_u) with filledcurves \
         fc rgb '#bbbbbb' fs solid 0.6 noborder title sprintf('experiment ± %g (digitisation)', ref_u), \
       for [i=1:words(runs)] word(runs, i).'/probes.csv' using "T_star":"L_star" with lines lt word(orders, i) + 0 \
         title 'q = '.word(orders, i), \
       ref.'/surge_front.csv' using "T_star":"L_star" with points @exp1 title 'experiment (Lobovský et al. 2014)' @bars @peer_plot
  unset output
}
