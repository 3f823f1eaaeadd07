# Fig. 5 (a)-(d) of the paper: water levels H* at the gauges H1-H4 against T*, each order, both experimental series.
# gnuplot -e "dir='reports/figures'; runs='DIR1 DIR2 DIR3'; orders='1 2 3'; ref='reference_data/lobovsky2014_h300'; out='fig5'" fig5_gauges.gp
# Optional unc='gauge_uncertainty.csv' (order,cell_m,gauge,T_star,H_star,U; wcbsmpm-report --figure-data): the grid
# study's pointwise ±U of the finest grid, drawn as an error bar every `stride` samples per order (default 20; give
# it only for that Δ): U changes from sample to sample, so a band at every sample is a field of stripes.
# Optional expband='gauge_experiment_band.csv' (gauge,T_star,H_min,H_max): the range of ETSIN 01 and 02, a grey band.
# The y-axis is autoscaled on the curves (a spray reading can reach H* ≈ 2); bars and bands do not widen it.
# Optional peers='DIR1 DIR2' and peer_names='NAME1 NAME2' (one word each): other solvers' run-format folders at this Δ
# (docs/run_format.md), drawn dashed in grey tones; they release the column at once (no gate).
load dir.'/style.gp'
if (!exists("stride")) stride = 20
peer_plot = ''
if (exists("peers")) peer_plot = "for [i=1:words(peers)] word(peers, i).'/probes.csv' using 'T_star':'H_'.gauge " . \
  "with lines lt (5 + i) title word(peer_names, i).' (no gate)', "
bands = ''
# Each order's bars start a third of a stride after the previous order's, so that they do not overlap; solid and thin
# whatever the order's dash type.
if (exists("unc")) bands = "for [i=1:words(orders)] unc every stride::((i - 1) * stride / 3) using 'T_star':" . \
  "(column('order') == word(orders, i) + 0 && strcol('gauge') eq gauge ? column('H_star') : NaN):'U' " . \
  "with yerrorbars lt word(orders, i) + 0 dt 1 lw 0.8 pt 7 ps 0.3 noautoscale title (i == 1 ? '±U, grid study' : ''), "
scatter = ''
if (exists("expband")) scatter = "expband using 'T_star':(strcol('gauge') eq gauge ? column('H_min') : NaN):'H_max' " . \
  "with filledcurves fc rgb '#aaaaaa' fs transparent solid 0.45 noborder noautoscale title 'ETSIN 01–02 range', "
gauges = 'H1 H2 H3 H4'
positions = '0.300 0.865 1.114 1.3625'
# End of the pre-reflection window of each gauge (validated before it, reported after it).
window_end = '6.0 6.0 6.0 5.5'
do for [fmt in "png svg"] {
  eval terminal(fmt, 1100, 780)
  set output out.'.'.fmt
  set multiplot layout 2,2 margins 0.07,0.98,0.08,0.95 spacing 0.08,0.12
  do for [g=1:4] {
    gauge = word(gauges, g)
    set title sprintf('(%s) gauge %s, x = %s m', word('a b c d', g), gauge, word(positions, g))
    set xlabel 'T* = t (g/h_0)^{1/2}'
    set ylabel sprintf('H*_%d = h_%d/h_0', g, g)
    set xrange [0:8]
    set yrange [0:*]
    set object 1 rect from word(window_end, g) + 0, graph 0 to 8, graph 1 fc rgb '#efefef' fs solid 1.0 noborder behind
    if (g == 1) { set key top right font ',9' } else { set key top left font ',9' }
    exp01 = ref.'/water_level_'.gauge.'_etsin01.csv'
    exp02 = ref.'/water_level_'.gauge.'_etsin02.csv'
    if (g == 1) {
      plot @bands @peer_plot for [i=1:words(runs)] word(runs, i).'/probes.csv' using "T_star":"H_".gauge with lines lt word(orders, i) + 0 \
             title 'q = '.word(orders, i), \
           exp01 using "T_star":"H_star" every 3 with points @exp1 title 'ETSIN 01'
    } else {
      plot @scatter @bands @peer_plot for [i=1:words(runs)] word(runs, i).'/probes.csv' using "T_star":"H_".gauge with lines lt word(orders, i) + 0 \
             title 'q = '.word(orders, i), \
           exp01 using "T_star":"H_star" every 3 with points @exp1 title 'ETSIN 01', \
           exp02 using "T_star":"H_star" every 3 with points @exp2 title 'ETSIN 02'
    }
  }
  unset multiplot
  unset output
}
