# Neighbour counts and time steps of one study, against h (or the swept
# parameter of a one-parameter sweep): mean/min/max neighbours, the regime
# quantities h/ε², ε/√τ, and the number of steps with τ.  Reads DIR/errors.csv
# and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/diagnostics.gp   → DIR/diagnostics.png
if (!exists("dir")) dir = "."
set datafile separator ","
set datafile missing ""
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
f = dir."/errors.csv"
a = strstrt(regime_line, "eps-alone") ? "eps" : strstrt(regime_line, "kappa-alone") ? "kappa_over_eps" : strstrt(regime_line, "cfl-alone") ? "cfl" : "h"
xl = a eq "h" ? "h" : a eq "eps" ? "ε" : a eq "cfl" ? "CFL number" : "κ'/ε"
set terminal pngcairo size 1500,460 font "sans,10"
set output dir."/diagnostics.png"
set multiplot layout 1,3 title title_line." — diagnostics\n{/*0.8 ".regime_line."}"
set logscale x
set format x "%g"
set grid
set xlabel xl
set key top right font ",9"
set logscale y
set ylabel "neighbours per particle"
plot f using (column(a)):"mean_neighbours" with linespoints pt 7 lw 2 title "mean", \
     f using (column(a)):"min_neighbours" with lines dt 2 title "min", \
     f using (column(a)):"max_neighbours" with lines dt 3 title "max"
set ylabel "regime quantities"
plot f using (column(a)):"h_over_eps2" with linespoints pt 7 title "h/ε²", \
     f using (column(a)):"eps_over_sqrt_tau" with linespoints pt 5 title "ε/√τ", \
     f using (column(a)):"cfl_number_max" with linespoints pt 9 title "max CFL number of a step"
set ylabel "steps"
set y2label "τ"
set y2tics
set logscale y2
set format y2 "%g"
plot f using (column(a)):"steps" with linespoints pt 7 lw 2 title "steps" axes x1y1, \
     f using (column(a)):"tau_min" with linespoints pt 6 title "τ_{min}" axes x1y2, \
     f using (column(a)):"tau_max" with lines dt 2 title "τ_{max}" axes x1y2
unset multiplot
set output
