# The maximum-principle violation the runs report (errors.csv
# max_principle_violation: at t_end, against [min(u⁰, b), max(u⁰, b)] of
# (75 i)) against q = τ_max h/ε², τ_max the largest CFL step of the run (the
# tau_max column), one curve per study in `dirs` (the max-principle-*
# studies), with a slope-1 line through the first point of the first study:
# the order DESIGN.md states for the one-step excess over the convex part
# (57)/(58).  Reads errors.csv only.
#   gnuplot -e "dirs='studies/results/max-principle-jittered-cfl ...'; out='studies/results/max-principle'" plots/max-principle.gp
set datafile separator ","
set datafile missing ""
label_of(d) = system("basename ".d." | sed 's/^max-principle-//'")
q_of(d, row) = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR==%d{print $c[\"tau_max\"]*$c[\"h_over_eps2\"]}' %s/errors.csv", row + 1, d)))
v_of(d, row) = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR==%d{print $c[\"max_principle_violation\"]}' %s/errors.csv", row + 1, d)))
q0 = q_of(word(dirs, 1), 1); v0 = v_of(word(dirs, 1), 1)
set terminal pngcairo size 860,560 font "sans,10"
set output out.".png"
set title "Maximum-principle violation at t_{end} (against min/max of u⁰ and b) vs τ_{max} h/ε²\n{/*0.85 jittered: periodic box, linear advection of a square wave; rings: unit disc, Eulerian rotation, ghosts or forces}" font ",10"
set logscale xy
set format x "%g"; set format y "%.0e"
set grid
set key bottom right font ",9"
set xlabel "q = τ_{max} h/ε²"
set ylabel "max\\_principle\\_violation"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using (column("tau_max")*column("h_over_eps2")):"max_principle_violation" \
       with linespoints pt 7 lw 1.5 title label_of(word(dirs,i)), \
     v0*(x/q0) with lines dt 3 lw 1.5 lc "gray40" title "slope 1"
set output
