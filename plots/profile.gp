# 1D solution profiles at t_end against the exact solution: u_k of the
# coarsest and of the finest finished point of one study, with the exact u at
# the finest point's particles.  Reads DIR/errors.csv, DIR/points/point-I.particles.csv
# and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/profile.gp   → DIR/profile.png
if (!exists("dir")) dir = "."
set datafile separator ","
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
regime_line = system("grep -m1 -E '^(regime|one-parameter)' ".dir."/table.md | cut -c1-160")
# The finished points of errors.csv (status ok), coarsest first.
files = system("awk -F, 'NR > 1 && $0 ~ /,ok,/ {printf \"point-%s.particles.csv \", $1}' ".dir."/errors.csv")
first = dir."/points/".word(files, 1)
last = dir."/points/".word(files, words(files))
n(file) = system("wc -l < ".file) - 1
# ε of a point (its index is in the file name), from errors.csv.
# (−1 for the finite-volume baseline, which has no ε.)
eps_of(file) = real(system(sprintf("awk -F, -v i=%s 'NR > 1 && $1 == i {print ($3 == \"\" ? -1 : $3)}' %s/errors.csv", system("echo ".file." | sed 's/.*point-\\([0-9]*\\).*/\\1/'"), dir)))
label_of(file) = eps_of(file) < 0 ? sprintf("finite volumes, N = %d", n(file)) : sprintf("SPH, N = %d, ε = %.3g", n(file), eps_of(file))
set terminal pngcairo size 1000,520 font "sans,10"
set output dir."/profile.png"
set title title_line."\n{/*0.8 ".regime_line."}"
set xlabel "x"
set ylabel "u"
set grid
set key outside right top font ",9"
plot last using "x":"u_exact" with lines lw 2 lc "black" title "exact", \
     first using "x":"u" with points pt 6 ps 0.6 lc rgb "#1f77b4" title label_of(first), \
     last using "x":"u" with lines lw 1.5 lc rgb "#d62728" title label_of(last)
set output
