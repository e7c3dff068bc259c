# Work–precision of one problem: the error of each setting (one curve, its
# points joined in the order of refinement) against the solver's CPU seconds
# (thread CPU, error-norm quadrature excluded), log–log, with the Pareto
# front of all the points drawn underneath: for a target error, the cheapest
# choice is the curve that touches the front there.  Reads FAMILY.csv and
# FAMILY.md, written by `sphconv work-precision`.
#   gnuplot -e "base='studies/results/wp-smooth'" plots/work-precision.gp
# writes BASE.png (pngcairo) and BASE.pdf (pdfcairo).
if (!exists("base")) base = "work-precision"
f = base.".csv"
set datafile separator ","
title_line = system("sed -n '1s/^### //p' ".base.".md")
norm_name = system("sed -n 's/^work–precision in \\([^:]*\\):.*/\\1/p' ".base.".md")
names = system("awk -F, 'NR > 1 && !seen[$1]++ { printf \"%s \", $1 }' ".f)
scheme(n) = system(sprintf("awk -F, '$1 == \"%s\" { print $2; exit }' %s", n, f))
set logscale xy
set format x "10^{%T}"; set format y "10^{%T}"
set mxtics 10; set mytics 10
set grid xtics ytics mxtics mytics lc "gray85", lc "gray93"
set xlabel "solver CPU seconds (thread CPU, norms excluded)"
set ylabel norm_name." error at t_{end}"
set key outside right top font ",9" spacing 1.15 title "setting"
# Okabe–Ito (colour-blind safe, no light yellow) for the SPH settings; the
# finite-volume baseline in black, order 1 solid and order 2 dashed.
array okabe[7] = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#999999"]
do for [i = 1:words(names)] {
  sc = scheme(word(names, i))
  if (sc eq "sph") { set style line i lc rgb okabe[(i - 1) % 7 + 1] lw 2 pt 7 ps 0.9 dt 1 }
  if (sc eq "fv1") { set style line i lc rgb "black" lw 2.5 pt 5 ps 1.0 dt 1 }
  if (sc ne "sph" && sc ne "fv1") { set style line i lc rgb "black" lw 2.5 pt 4 ps 1.0 dt 2 }
}
front = "< awk -F, 'NR > 1 && $8 == 1 { print $5 \",\" $7 }' ".f." | sort -t, -g -k1"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 980,600 font "sans,10"; set output base.".png" }
  else { set terminal pdfcairo size 9.8in,6in font "sans,10"; set output base.".pdf" }
  set title title_line."\n{/*0.8 the grey band is the Pareto front: no point is both cheaper and more accurate}"
  plot front using 1:2 with lines lw 9 lc "gray80" title "Pareto front", \
       for [i = 1:words(names)] f using (strcol(1) eq word(names, i) ? column("solver_seconds") : 1/0):(column("error")) \
         with linespoints ls i title word(names, i)
  set output
}
