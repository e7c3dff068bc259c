# Log–log error against h and against ε for one study, with reference slopes
# and the least-squares rates of fits.csv in the key; for a one-parameter
# sweep, the error against the swept parameter (no rate).  Reads
# DIR/errors.csv, DIR/fits.csv and the title and regime lines of DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/convergence.gp
# writes DIR/convergence.png (pngcairo) and DIR/convergence.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/convergence"
set datafile separator ","
set datafile missing ""
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
f = dir."/errors.csv"
rate(norm, against) = system(sprintf("awk -F, '$1==\"%s\" && $2==\"%s\"{s=$3; c=$4} END{if (s==\"\") print \"–\"; else if (c==\"\") printf \"%%.3g\", s; else printf \"%%.3g ± %%.2g\", s, c}' %s/fits.csv", norm, against, dir))
one_parameter = strstrt(regime_line, "one-parameter") > 0
axes = one_parameter ? (strstrt(regime_line, "eps-alone") ? "eps" : strstrt(regime_line, "kappa-alone") ? "kappa_over_eps" : "cfl") : strstrt(regime_line, "h-alone") ? "h" : "h eps"
label(a) = a eq "h" ? "h" : a eq "eps" ? "ε (support radius)" : a eq "cfl" ? "CFL number" : "κ'/ε"
rate_axis(a) = a eq "kappa_over_eps" ? "kappa_ratio" : a
set logscale xy
set format x "%.3g"; set format y "%.3g"
set grid
set key bottom right font ",9" spacing 1.1
set ylabel "error at t_{end}"
set autoscale fix
set offsets graph 0.06, graph 0.06, graph 0.08, graph 0.08
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size (one_parameter ? 700 : 1200),540 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size (one_parameter ? 7 : 12)in,5.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,words(axes) title title_line."\n{/*0.8 ".regime_line."}"
  do for [a in axes] {
    # Reference slopes anchored at the first point with an L¹ value.
    x0 = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR>1 && $c[\"L1\"]!=\"\"{print $c[\"%s\"]; exit}' %s", a, f)))
    e0 = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR>1 && $c[\"L1\"]!=\"\"{print $c[\"L1\"]; exit}' %s", f)))
    set xlabel label(a)
    # Tics a factor 2 apart when the data span less than two decades.
    stats f using (column(a)):(column("L1")) nooutput
    ratio_x = STATS_max_x / STATS_min_x
    x_lo = STATS_min_x; x_hi = STATS_max_x
    stats f using (column("L2") > column("L1") ? column("L2") : column("L1")):(column("L1") < column("L1_loc") ? column("L1") : column("L1_loc")) nooutput
    ratio_y = STATS_max_x / STATS_min_y
    if (ratio_x < 100) { set xtics 2 } else { set xtics autofreq }
    if (ratio_y < 100) { set ytics 2 } else { set ytics autofreq }
    # Every error exactly 0 (a uniform state at rest to round-off): nothing
    # to draw on log axes; say so instead of failing.
    if (STATS_max_x <= 0) {
      set yrange [1e-17:1]; set ytics autofreq; set xrange [x_lo / 1.5:x_hi * 1.5]
      set label 99 "every error is 0 (the exact solution is kept)" at graph 0.5, 0.5 center
      plot 1e-300 notitle
      unset label 99
      set yrange [*:*]; set xrange [*:*]
    } else {
    plot f using (column(a)):(column("L1")) with linespoints pt 7 lw 2 title "L¹ (fit ".rate("L1", rate_axis(a)).")", \
         f using (column(a)):(column("L2")) with linespoints pt 5 title "L² (fit ".rate("L2", rate_axis(a)).")", \
         f using (column(a)):(column("L1_loc")) with linespoints pt 9 dt 2 title "L¹_{loc} (fit ".rate("L1_loc", rate_axis(a)).")", \
         (one_parameter ? 1/0 : e0*(x/x0)**1.0) with lines dt 3 lc "gray40" title (one_parameter ? "" : "slope 1"), \
         (one_parameter ? 1/0 : e0*(x/x0)**0.5) with lines dt 4 lc "gray60" title (one_parameter ? "" : "slope 1/2")
    }
  }
  unset multiplot
  set output
}
