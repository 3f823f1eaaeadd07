# Lobovský et al. (2014) Fig. 31: pressure at S2 (z = 15 mm on the downstream wall), the experiment's 2.5-97.5 %
# band and median over 100 repetitions, and the simulated S2 (filtered P*) per order at one Δ.
# gnuplot -e "dir='reports/figures'; ref='reference_data/lobovsky2014_h300'; files='F1 F2 F3'; orders='1 2 3'; cell='0.02'; out='fig'" fig_pressure_s2.gp
# files: figures/data/pressure_s2_<label>.csv of wcbsmpm-report --figure-data (T_star, P_star_raw, P_star_filtered,
# window_samples). (a) the whole range, with the first-impact peaks; (b) the same with P* cut to the band's range.
# The SVG takes every 5th sample of the band and of the simulated series (the filtered series is smooth over its window
# of ≥ 100 samples at 20 kHz; all of them make an SVG of several MB); the PNG takes every sample.
# Optional peer_files='F1 F2' and peer_names='NAME1 NAME2' (one word each): other solvers' S2 at this Δ, filtered alike
# (figures/data/pressure_s2_peer_<name>_d<Δ>.csv), drawn dashed in grey tones.
load dir.'/style.gp'
band = ref.'/pressure_S2_percentiles.csv'
peer_plot = ''
if (exists("peer_files")) peer_plot = ", for [i=1:words(peer_files)] word(peer_files, i) every stride using 'T_star':" . \
  "'P_star_filtered' with lines lt (5 + i) " . \
  "title word(peer_names, i).', filtered (no gate)'"
do for [fmt in "png svg"] {
  eval terminal(fmt, 1100, 820)
  stride = (fmt eq "svg") ? 5 : 1
  set output out.'.'.fmt
  set multiplot layout 2,1 margins 0.08,0.98,0.08,0.95 spacing 0.08,0.11
  do for [panel=1:2] {
    if (panel == 1) {
      set title sprintf('(a) S2, z = 15 mm: experiment (100 runs) and simulation, {/Symbol D} = %s m', cell)
      set yrange [*:*]
    } else {
      set title '(b) the same, P* cut to the band'
      set yrange [-0.2:3.0]
    }
    set xlabel 'T* = t (g/h_0)^{1/2}'
    set ylabel 'P* = P/({/Symbol r}_0 g h_0)'
    set xrange [2.0:7.0]
    set key top right font ',9'
    plot band every stride using "T_star":"P_star_p2_5":"P_star_p97_5" with filledcurves fc rgb '#bbbbbb' fs solid 0.6 noborder \
           title 'experiment 2.5-97.5 %', \
         band every stride using "T_star":"P_star_median" with lines lc rgb '#000000' lw 1.5 dt 1 title 'experiment median', \
         for [i=1:words(files)] word(files, i) every stride using "T_star":"P_star_filtered" with lines lt word(orders, i) + 0 lw 1.4 \
           title 'q = '.word(orders, i).', filtered' @peer_plot
  }
  unset multiplot
  unset output
}
