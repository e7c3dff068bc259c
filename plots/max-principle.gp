# The maximum-principle violation of (75 i) against q = τ_max h/ε², τ_max the
# largest CFL step of the run (errors.csv tau_max), one curve per study in
# `dirs` (the max-principle-* studies).  Left: max_principle_violation, the
# running maximum over the run against [min(u⁰, b), max(u⁰, b)]; right:
# max_principle_step_violation, the largest excess of one step over its own
# bounds [min(uⁿ, bⁿ), max(uⁿ, bⁿ)] — the O(τ h/ε²) remainder of the convex
# decomposition (57)/(58).  Slope-1 lines through each
# panel's first point.  Reads errors.csv only.
#   gnuplot -e "dirs='studies/results/max-principle-jittered-cfl ...'; out='studies/results/max-principle'" plots/max-principle.gp
set datafile separator ","
set datafile missing ""
label_of(d) = system("basename ".d." | sed 's/^max-principle-//'")
col_of(d, row, expr) = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR==%d{print %s}' %s/errors.csv", row + 1, expr, d)))
q0 = col_of(word(dirs, 1), 1, '$c["tau_max"]*$c["h_over_eps2"]')
v0 = col_of(word(dirs, 1), 1, '$c["max_principle_violation"]')
s0 = col_of(word(dirs, 1), 1, '$c["max_principle_step_violation"]')
set terminal pngcairo size 1200,540 font "sans,10"
set output out.".png"
set multiplot layout 1,2 title "Maximum principle (75 i) outside the proof, against q = τ_{max} h/ε²\n{/*0.85 jittered: periodic box, linear advection of a square wave; rings: unit disc, Eulerian rotation, ghosts or forces}" font ",10"
set logscale xy
set format x "%g"; set format y "%.0e"
set grid
set key bottom right font ",9"
set xlabel "q = τ_{max} h/ε²"
set title "running violation vs min/max of u⁰ and b (what runs report)" font ",9"
set ylabel "max\\_principle\\_violation"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using (column("tau_max")*column("h_over_eps2")):"max_principle_violation" \
       with linespoints pt 7 lw 1.5 title label_of(word(dirs,i)), \
     v0*(x/q0) with lines dt 3 lw 1.5 lc "gray40" title "slope 1"
set title "one step's excess over its own bounds" font ",9"
set ylabel "max\\_principle\\_step\\_violation"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using (column("tau_max")*column("h_over_eps2")):"max_principle_step_violation" \
       with linespoints pt 7 lw 1.5 title label_of(word(dirs,i)), \
     s0*(x/q0) with lines dt 3 lw 1.5 lc "gray40" title "slope 1"
unset multiplot
set output
