# The error floor study: L¹ against h for fixed neighbours and for the theory
# regime, on regular and on jittered particles (one curve per study in
# `dirs`), with the title of each study's table.md as its label.
#   gnuplot -e "dirs='studies/results/floor-fixed-lattice ...'; out='studies/results/floor'" plots/floor.gp
set datafile separator ","
set datafile missing ""
label_of(d) = system("sed -n '1s/^### floor study: sin 2πx advection, //p' ".d."/table.md")
set terminal pngcairo size 1200,520 font "sans,10"
set output out.".png"
set multiplot layout 1,2 title "Error floor: fixed neighbours vs the theory regime, regular vs jittered particles (sin 2πx advection, t = 0.5)"
set logscale xy
set format x "%g"; set format y "%g"
set grid
set key bottom right font ",9"
set ylabel "L¹ error"
set xlabel "h"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "h":"L1" with linespoints pt 7 lw 1.5 title label_of(word(dirs,i))
set xlabel "h/ε² (the consistency defect on jittered sets)"
set key top left
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "h_over_eps2":"L1" with linespoints pt 7 lw 1.5 title label_of(word(dirs,i))
unset multiplot
set output
