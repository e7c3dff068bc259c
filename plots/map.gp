# 2D maps at t_end of u and of the error u_k − u(x_k) at the particles of the
# finest finished point of one study.  u gets a sequential palette (viridis)
# over [min u, max u] when it keeps one sign (an undershoot under 1 % of
# max |u| does not count), a diverging one symmetric about 0 when it changes sign; the signed error always the diverging one, symmetric
# about 0.  Reads DIR/errors.csv, DIR/points/point-I.particles.csv and
# DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/map.gp
# writes DIR/map.png (pngcairo) and DIR/map.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/map"
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
# The finished points of errors.csv (status ok), coarsest first.
files = system("awk -F, 'NR > 1 && $0 ~ /,ok,/ {printf \"point-%s.particles.csv \", $1}' ".dir."/errors.csv")
last = dir."/points/".word(files, words(files))
N = system("wc -l < ".last) - 1
stats last using "u" nooutput
u_lo = STATS_min; u_hi = STATS_max
u_m = abs(u_lo) > abs(u_hi) ? abs(u_lo) : abs(u_hi)
u_signed = u_lo < -0.01 * u_m && u_hi > 0.01 * u_m
stats last using (column("u") - column("u_exact")) nooutput
e_m = abs(STATS_min) > abs(STATS_max) ? abs(STATS_min) : abs(STATS_max)
if (!(e_m > 0)) { e_m = 1e-16 }   # an error exactly 0: any symmetric range
# u constant (to round-off: a spread under 1e-12 max |u|): a range of ±0.5
# about it, as no colour scale resolves 1e-16.
u_constant = !(u_hi - u_lo > 1e-12 * u_m)
if (u_constant) { u_lo = u_lo - 0.5; u_hi = u_hi + 0.5; u_signed = 0 }
set view map
set size ratio -1
set xlabel "x"; set ylabel "y"
unset key
unset grid
ps = N > 20000 ? 0.25 : 0.5
# On a full lattice (as many distinct x times distinct y as particles, in
# scan order) the particles are drawn as an image, one pixel a cell: exact,
# and the PDF then holds one embedded image instead of N squares (a 400 × 400
# lattice: ~20 kB against 6 MB).  Other sets (jittered, clipped to a disc or
# polygon) are drawn as points.
lattice = system(sprintf("awk -F, 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next} {x[$c[\"x\"]]; y[$c[\"y\"]]; n++} END {print (length(x) * length(y) == n && n > 3) ? 1 : 0}' %s", last)) eq "1"
style = lattice ? "with image" : "with points pt 5 ps ps palette"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1300,580 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 13in,5.8in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,2 title title_line.sprintf("\n{/*0.8 finest point, N = %d}", N)
  set title "u at t_{end}".(u_constant ? " (constant to round-off)" : "")
  set cblabel "u"
  if (u_signed) { eval "set palette ".palette_diverging; set cbrange [-u_m:u_m] } else { eval "set palette ".palette_sequential; set cbrange [u_lo:u_hi] }
  splot last using "x":"y":(0):"u" @style
  set title "error u_k − u(x_k) at t_{end}"
  set cblabel "u_k − u(x_k)"
  eval "set palette ".palette_diverging
  set cbrange [-e_m:e_m]
  splot last using "x":"y":(0):(column("u") - column("u_exact")) @style
  unset multiplot
  set output
}
