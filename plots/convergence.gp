# Log–log error against h and against ε for one study, with labelled
# reference slopes 1 and 1/2 and the least-squares rates of fits.csv in the
# key; for a one-parameter sweep, the error against the swept parameter (no
# rate, no slope).  L¹_loc is drawn with open symbols and dashes over L¹, so
# that it stays visible where the two coincide (no boundary: the key then says
# "= L¹").  Reads DIR/errors.csv, DIR/fits.csv and the title and regime lines
# of DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/convergence.gp
# writes DIR/convergence.png (pngcairo) and DIR/convergence.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/convergence"
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
f = dir."/errors.csv"
rate(norm, against) = system(sprintf("awk -F, '$1==\"%s\" && $2==\"%s\"{s=$3; c=$4} END{if (s==\"\") print \"–\"; else if (c==\"\") printf \"%%.3g\", s; else printf \"%%.3g ± %%.2g\", s, c}' %s/fits.csv", norm, against, dir))
one_parameter = strstrt(regime_line, "one-parameter") > 0
axes = one_parameter ? (strstrt(regime_line, "eps-alone") ? "eps" : strstrt(regime_line, "kappa-alone") ? "kappa_over_eps" : "cfl") : strstrt(regime_line, "h-alone") ? "h" : "h eps"
label(a) = a eq "h" ? "particle spacing h" : a eq "eps" ? "support radius ε" : a eq "cfl" ? "CFL number" : "κ'/ε"
rate_axis(a) = a eq "kappa_over_eps" ? "kappa_ratio" : a
# A norm's key entry: its name and, along a refinement path, its fitted rate.
entry(name, norm, a) = one_parameter ? name : name." (fit ".rate(norm, rate_axis(a)).")"
# L¹_loc equal to L¹ at every point (to 1e-12 relative): no boundary layer to leave out.
loc_is_l1 = system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i; next} $c[\"L1\"]!=\"\"{d=$c[\"L1\"]-$c[\"L1_loc\"]; if (d<0) d=-d; if (d>1e-12*$c[\"L1\"]) n++} END{print n+0}' %s", f)) eq "0"
pos(c) = column(c) > 0 ? column(c) : 1/0
set key below center horizontal maxrows 3 font ",9" spacing 1.15 samplen 3 width 1
set bmargin 8
set ylabel "error at t_{end}"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size (one_parameter ? 700 : 1200),580 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size (one_parameter ? 7 : 12)in,5.8in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,words(axes) title title_line."\n{/*0.8 ".regime_line."}"
  do for [a in axes] {
    # Reference slopes through 0.6 × the L¹ of the finest point (the last
    # with an L¹ value), below the data they are compared with.
    x0 = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR>1 && $c[\"L1\"]!=\"\"{v=$c[\"%s\"]} END{print v}' %s", a, f)))
    e0 = 0.6 * real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR>1 && $c[\"L1\"]!=\"\"{v=$c[\"L1\"]} END{print v}' %s", f)))
    set xlabel label(a)
    call plots_dir."/extent.gp" f 'column(a)'
    x_lo = extent_lo; x_hi = extent_hi
    # The y range over every positive L¹, L², L¹_loc (0 on log axes is left out).
    y_lo = 1e300; y_hi = 0
    do for [c in "L1 L2 L1_loc"] {
      call plots_dir."/extent.gp" f sprintf('column("%s")', c)
      y_lo = extent_lo < y_lo ? extent_lo : y_lo; y_hi = extent_hi > y_hi ? extent_hi : y_hi
    }
    call plots_dir."/log-axis.gp" "x" x_lo x_hi
    # Every error exactly 0 (a uniform state at rest to round-off): nothing
    # to draw on log axes; say so instead of failing.
    if (!(y_hi > 0)) {
      call plots_dir."/log-axis.gp" "y" 1e-17 1
      set label 99 "every error is 0 (the exact solution is kept)" at graph 0.5, 0.5 center
      plot 1e-300 notitle
      unset label 99
    } else {
      if (!one_parameter && e0 > 0 && e0 < y_lo) { y_lo = e0 }
      call plots_dir."/log-axis.gp" "y" y_lo y_hi
      # Each slope's name on its line: 40 % (slope 1) or 75 % (slope 1/2) of
      # the way across in log h, or before the line leaves the frame's top.
      label_x(p, frac) = (x0 * (x_hi / x0)**frac < x0 * (y_hi / e0)**(1.0 / p) / 1.5) ? x0 * (x_hi / x0)**frac : x0 * (y_hi / e0)**(1.0 / p) / 1.5
      unset label 1; unset label 2
      if (!one_parameter && x_hi > x0) {
        lx1 = label_x(1.0, 0.4); lx2 = label_x(0.5, 0.75)
        set label 1 "slope 1" at lx1, e0 * (lx1 / x0) offset 0.5, -0.7 left font ",9" tc rgb "#555555"
        set label 2 "slope 1/2" at lx2, e0 * (lx2 / x0)**0.5 offset 0.5, -0.7 left font ",9" tc rgb "#555555"
      }
      plot f using (column(a)):(pos("L1")) with linespoints lt 1 lw 2 ps 1.1 title entry("L¹", "L1", a), \
           f using (column(a)):(pos("L2")) with linespoints lt 3 ps 1.0 title entry("L²", "L2", a), \
           f using (column(a)):(pos("L1_loc")) with linespoints lt 2 pt 6 ps 1.8 dt 2 title (loc_is_l1 ? "L¹_{loc} = L¹ (no boundary)" : entry("L¹_{loc}", "L1_loc", a)), \
           (one_parameter ? 1/0 : e0*(x/x0)**1.0) with lines ls 20 dt 3 title (one_parameter ? "" : "slope 1"), \
           (one_parameter ? 1/0 : e0*(x/x0)**0.5) with lines ls 20 dt 4 title (one_parameter ? "" : "slope 1/2")
      unset label 1; unset label 2
    }
  }
  unset multiplot
  set output
}
