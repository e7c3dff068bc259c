# 1D solution profiles at t_end against the exact solution: u_k of the
# coarsest and of the finest finished point of one study, with the exact u at
# the finest point's particles.  Reads DIR/errors.csv, DIR/points/point-I.particles.csv
# and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/profile.gp
# writes DIR/profile.png (pngcairo) and DIR/profile.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/profile"
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
# The finished points of errors.csv (status ok), coarsest first.
files = system("awk -F, 'NR > 1 && $0 ~ /,ok,/ {printf \"point-%s.particles.csv \", $1}' ".dir."/errors.csv")
first = dir."/points/".word(files, 1)
last = dir."/points/".word(files, words(files))
n(file) = system("wc -l < ".file) - 1
# h and ε of a point (its index is in the file name), from errors.csv.
index_of(file) = system("echo ".file." | sed 's/.*point-\\([0-9]*\\).*/\\1/'")
# (−1 where the column is empty: the finite-volume baseline has no ε.)
col_of(file, c) = real(system(sprintf("awk -F, -v i=%s -v c=%d 'NR > 1 && $1 == i {print ($c == \"\" ? -1 : $c)}' %s/errors.csv", index_of(file), c, dir)))
name(file) = col_of(file, 3) < 0 ? sprintf("finite volumes, N = %d, h = %.3g", n(file), col_of(file, 2)) \
                                  : sprintf("SPH, N = %d, h = %.3g, ε = %.3g", n(file), col_of(file, 2), col_of(file, 3))
set xlabel "x"
set ylabel "u at t_{end}"
set key below center horizontal font ",9" samplen 3
set bmargin 6
# Room above and below the data, so a curve at the range's edge stays visible.
set offsets 0, 0, graph 0.05, graph 0.05
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1000,560 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 10in,5.6in font "sans,10"; set output out.".pdf" }
  set title title_line."\n{/*0.8 ".regime_line."}"
  plot last using "x":"u_exact" with lines lw 2.5 lc rgb "#000000" title "exact", \
       first using "x":"u" with points lt 2 pt 6 ps 0.8 lw 1.2 title name(first), \
       last using "x":"u" with lines lt 1 lw 1.5 title name(last)
  set output
}
