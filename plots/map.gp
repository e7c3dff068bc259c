# 2D maps at t_end of u and of the error u_k − u(x_k) at the particles of the
# finest finished point of one study.  Reads DIR/errors.csv, DIR/points/point-I.particles.csv
# and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/map.gp   → DIR/map.png
if (!exists("dir")) dir = "."
set datafile separator ","
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
# The finished points of errors.csv (status ok), coarsest first.
files = system("awk -F, 'NR > 1 && $0 ~ /,ok,/ {printf \"point-%s.particles.csv \", $1}' ".dir."/errors.csv")
last = dir."/points/".word(files, words(files))
N = system("wc -l < ".last) - 1
set terminal pngcairo size 1300,560 font "sans,10"
set output dir."/map.png"
set multiplot layout 1,2 title title_line.sprintf("\n{/*0.8 finest point, N = %d}", N)
set view map
set size ratio -1
set xlabel "x"; set ylabel "y"
unset key
ps = N > 20000 ? 0.25 : 0.5
set title "u"
set palette defined (-1 "#3b4cc0", 0 "#f7f7f7", 1 "#b40426")
splot last using "x":"y":(0):"u" with points pt 5 ps ps palette
set title "error u_k − u(x_k)"
stats last using (column("u") - column("u_exact")) nooutput
m = abs(STATS_min) > abs(STATS_max) ? abs(STATS_min) : abs(STATS_max)
set cbrange [-m:m]
splot last using "x":"y":(0):(column("u") - column("u_exact")) with points pt 5 ps ps palette
unset multiplot
set output
