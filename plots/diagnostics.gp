# Neighbour counts and time steps of one study, against h (or the swept
# parameter of a one-parameter sweep): mean/min/max neighbours, the regime
# quantities h/ε², ε/√τ and the largest CFL number of a step, and the number
# of steps with τ.  Reads DIR/errors.csv and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/diagnostics.gp
# writes DIR/diagnostics.png (pngcairo) and DIR/diagnostics.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/diagnostics"
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
f = dir."/errors.csv"
a = strstrt(regime_line, "eps-alone") ? "eps" : strstrt(regime_line, "kappa-alone") ? "kappa_over_eps" : strstrt(regime_line, "cfl-alone") ? "cfl" : "h"
xl = a eq "h" ? "particle spacing h" : a eq "eps" ? "support radius ε" : a eq "cfl" ? "CFL number" : "κ'/ε"
pos(c) = column(c) > 0 ? column(c) : 1/0
lo = 1e300; hi = 0
set key below center horizontal maxrows 3 font ",9" spacing 1.1 samplen 3
set bmargin 8
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1500,540 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 15in,5.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,3 title title_line." — diagnostics\n{/*0.8 ".regime_line."}"
  set xlabel xl
  do for [panel = 1:3] {
    cols = panel == 1 ? "mean_neighbours min_neighbours max_neighbours" : panel == 2 ? "h_over_eps2 eps_over_sqrt_tau cfl_number_max" : "steps"
    unset logscale; unset y2tics; unset y2label
    call plots_dir."/extent.gp" f 'column(a)'
    x_lo = extent_lo; x_hi = extent_hi
    lo = 1e300; hi = 0
    do for [c in cols] {
      call plots_dir."/extent.gp" f sprintf('column("%s")', c)
      lo = extent_lo < lo ? extent_lo : lo; hi = extent_hi > hi ? extent_hi : hi
    }
    call plots_dir."/extent.gp" f 'column("tau_min")'
    t_lo = extent_lo
    call plots_dir."/extent.gp" f 'column("tau_max")'
    t_hi = extent_hi
    call plots_dir."/log-axis.gp" "x" x_lo x_hi
    call plots_dir."/log-axis.gp" "y" lo hi
    if (panel == 1) {
      set ylabel "neighbours per particle"
      plot f using (column(a)):(pos("mean_neighbours")) with linespoints lt 1 lw 2 title "mean", \
           f using (column(a)):(pos("min_neighbours")) with linespoints lt 2 pt 6 dt 2 title "min", \
           f using (column(a)):(pos("max_neighbours")) with linespoints lt 3 pt 8 dt 4 title "max"
    }
    if (panel == 2) {
      set ylabel "h/ε², ε/√τ, CFL number"
      plot f using (column(a)):(pos("h_over_eps2")) with linespoints lt 1 title "h/ε²", \
           f using (column(a)):(pos("eps_over_sqrt_tau")) with linespoints lt 2 title "ε/√τ", \
           f using (column(a)):(pos("cfl_number_max")) with linespoints lt 3 dt 2 title "largest CFL number of a step"
    }
    if (panel == 3) {
      set ylabel "steps"
      set y2label "time step τ"
      set ytics nomirror
      call plots_dir."/log-axis.gp" "y2" t_lo t_hi
      set y2tics
      plot f using (column(a)):(pos("steps")) with linespoints lt 1 lw 2 title "steps" axes x1y1, \
           f using (column(a)):(pos("tau_min")) with linespoints lt 2 pt 6 title "τ_{min}" axes x1y2, \
           f using (column(a)):(pos("tau_max")) with linespoints lt 3 pt 8 dt 2 title "τ_{max}" axes x1y2
      unset y2tics; unset y2label; set ytics mirror; unset logscale y2
    }
  }
  unset multiplot
  set output
}
