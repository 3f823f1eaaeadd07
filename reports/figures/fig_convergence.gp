# Convergence: error against the mesh size per order (log-log) with least-squares fits over the 3 finest levels.
# gnuplot -e "dir='reports/figures'; conv='BUILD/verification/runs/convergence'; out='fig_convergence'" fig_convergence.gp
# Reads the ConvergenceStudy tables <conv>/<study>/<quantity>.csv (columns h,error,pairwise_order) of ctest -L convergence.
load dir.'/style.gp'
set fit quiet
set fit logfile '/dev/null'
set logscale xy
set format y '10^{%L}'
set key top left font ',9' spacing 1.0 samplen 3
set autoscale xfix
set offsets graph 0.08, graph 0.08, graph 0.55, 0
set xtics ('0.002' 0.002, '0.005' 0.005, '0.01' 0.01, '0.02' 0.02, '0.05' 0.05)
# Panels: study list, quantity, title, x label; one line style per study (q = 1, 2, 3, q = 3 with Gauss placement).
wave = 'wave_q1_uniform_ppc2 wave_q2_uniform_ppc2 wave_q3_uniform_ppc2 wave_q3_gauss_ppc2'
hydro = 'hydrostatic_q1_uniform_ppc2 hydrostatic_q2_uniform_ppc2 hydrostatic_q3_uniform_ppc2 hydrostatic_q3_gauss_ppc2'
crossing = 'crossing_q1_uniform_ppc2 crossing_q2_uniform_ppc2'
wave_labels = 'q = 1|q = 2|q = 3 (clamped)|q = 3 (Gauss placement)'
panel_studies(p) = p == 1 ? wave : p == 2 ? wave : p == 3 ? hydro : crossing
panel_quantity(p) = p == 1 ? 'displacement_T4' : p == 2 ? 'pressure_T4' : p == 3 ? 'pressure_end' : 'displacement_T'
panel_title(p) = p == 1 ? '(a) standing wave, displacement at T/4' : p == 2 ? '(b) standing wave, pressure at T/4' : \
                 p == 3 ? '(c) hydrostatic column, pressure at 0.05 s' : '(d) grid crossing (A/ω = L/64), displacement at T'
# Label of a study from its name: q and the particle placement.
study_label(s) = sprintf('q = %s%s', s[strstrt(s, '_q') + 2:strstrt(s, '_q') + 2], strstrt(s, 'gauss') ? ' (Gauss placement)' : '')
study_lt(s) = strstrt(s, 'gauss') ? 4 : int(s[strstrt(s, '_q') + 2:strstrt(s, '_q') + 2])
file_exists(f) = int(system('[ -f "'.f.'" ] && echo 1 || echo 0'))
array A[8]
array P[8]
array L[8]
array U[8]
do for [fmt in "png svg"] {
  eval terminal(fmt, 1100, 820)
  set output out.'.'.fmt
  set multiplot layout 2,2 margins 0.08,0.98,0.08,0.95 spacing 0.09,0.12
  do for [p=1:4] {
    studies = panel_studies(p)
    quantity = panel_quantity(p)
    set title panel_title(p)
    set xlabel (p == 3 ? 'cell size Δ (m)' : 'h = L/N (m)')
    set ylabel 'error (normalised)'
    n = 0
    list = ''
    do for [k=1:words(studies)] {
      f = conv.'/'.word(studies, k).'/'.quantity.'.csv'
      if (file_exists(f)) {
        n = n + 1
        list = list.' '.word(studies, k)
        stats f using 1 nooutput
        m = STATS_records
        first = (m > 3 ? m - 3 : 0)
        stats f using 1 every ::first nooutput
        L[n] = STATS_min
        U[n] = STATS_max
        a = 1.0
        b = 1.0
        fit a + b * x f using (log($1)):(log($2)) every ::first via a, b
        A[n] = a
        P[n] = b
      }
    }
    plot for [k=1:n] conv.'/'.word(list, k).'/'.quantity.'.csv' using 1:2 with points lt study_lt(word(list, k)) pt 7 ps 0.9 notitle, \
         for [k=1:n] [t=L[k]:U[k]] '+' using (t):(exp(A[k]) * t**P[k]) with lines lt study_lt(word(list, k)) \
           title sprintf('%s: slope %.2f', study_label(word(list, k)), P[k])
  }
  unset multiplot
  unset output
}
