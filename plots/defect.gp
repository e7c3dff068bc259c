# The uniform-state defect of the boundary models (the defect-* studies):
# max_k |Σ_{l∈K∪G} w̃_l ∇ζ^ε(x_k − x_l)| for ghosts (the extended rule (20)),
# max over particles outside the cut-off zone of |Σ_l w_l 2 A_kl| for forces,
# against h, near flat walls and corners (unit square) and a curved wall (disc).
#   gnuplot -e "dirs='studies/results/defect-box-ghost ...'; out='studies/results/defect'" plots/defect.gp
set datafile separator ","
set datafile missing ""
label_of(d) = system("basename ".d)
set terminal pngcairo size 900,560 font "sans,10"
set output out.".png"
set title "Uniform-state defect of the boundary models (box, disc: rings or clipped lattice, polygons)\ntheory regime ε = ε0 (h/h0)^{0.4}, κ' = ε" font ",9"
set logscale xy
set format x "%g"; set format y "%.0e"
set grid
set key center right font ",9"
set xlabel "h"
set ylabel "defect (round-off ≈ 1e-14 on lattices)"
set yrange [1e-16:100]
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "h":"equilibrium_defect" with linespoints lc i pt (i - 1) % 6 + 4 ps 1.2 lw 1.5 title label_of(word(dirs,i))
set output
