# Sensitivity study: front L* RMS and gauge score of the paper set-up and of each modelling variant (bar chart).
# gnuplot -e "dir='reports/figures'; data='OUT/figures/data/sensitivity.csv'; out='fig_sensitivity'" fig_sensitivity.gp
# data: label,description,front_rms,arrival_error,gauge_score (written by wcbsmpm-report --figure-data).
load dir.'/style.gp'
unset key
set grid xtics
set grid noytics
set style fill solid 0.85 border lc rgb '#333333'
set linetype 11 lc rgb '#1b6ca8' lw 1 dt 1
set linetype 12 lc rgb '#27ae60' lw 1 dt 1
set yrange [:] reverse
set offsets 0, 0, 0.6, 0.6
set ytics scale 0 font ',10'
stats data using 3 nooutput
n = STATS_records
front_max = STATS_max
stats data using 5 nooutput
gauge_max = STATS_max
# The tolerances of the paper set-up at Δ = 0.02 m (reports/validation/tolerances.hpp).
front_tol = 0.10
gauge_tol = 0.05
do for [fmt in "png svg"] {
  H = 150 + 42 * n
  eval terminal(fmt, 1100, H)
  set output out.'.'.fmt
  set multiplot layout 1,2 margins 0.36,0.98,70.0 / H,1 - 40.0 / H spacing 0.03
  set title 'front L* RMS, T* ∈ [0, 2.42]'
  set xlabel 'L* RMS'
  set xrange [0:1.15 * (front_max > front_tol ? front_max : front_tol)]
  set arrow 1 from front_tol, graph 0 to front_tol, graph 1 nohead dt 2 lc rgb '#c0392b' lw 1.5
  plot data using ($3 / 2):0:(0):3:($0 - 0.35):($0 + 0.35):ytic(2) with boxxyerror lt 11
  unset arrow 1
  set title 'gauge score: mean pre-reflection H* RMS'
  set xlabel 'H* RMS'
  set xrange [0:1.15 * (gauge_max > gauge_tol ? gauge_max : gauge_tol)]
  set ytics format ''
  set ytics ('' 0)
  set arrow 1 from gauge_tol, graph 0 to gauge_tol, graph 1 nohead dt 2 lc rgb '#c0392b' lw 1.5
  plot data using ($5 / 2):0:(0):5:($0 - 0.35):($0 + 0.35) with boxxyerror lt 12
  unset arrow 1
  unset multiplot
  unset output
}
