# The uniform-state defect of the boundary models (the defect-* studies):
# max_k |Σ_{l∈K∪G} w̃_l ∇ζ^ε(x_k − x_l)| for ghosts (the extended rule (20)),
# max over particles outside the cut-off zone of |Σ_l w_l 2 A_kl| for forces,
# against h, near flat walls and corners (unit square) and a curved wall (disc).
# Each curve is named from its study's title: the model, then the domain.
#   gnuplot -e "dirs='studies/results/defect-box-ghost ...'; out='studies/results/defect'" plots/defect.gp
# writes OUT.png (pngcairo) and OUT.pdf (pdfcairo).
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
files = system("for d in ".dirs."; do printf '%s/errors.csv ' $d; done")
# "uniform-state defect of the ghost model near the curved wall of the unit
# disc (ring particles, Eulerian rotation, t = 0.05)" → "ghost: curved wall
# of the unit disc (ring particles)".
label_of(d) = system("sed -n '1{s/^### uniform-state defect of the \\([a-z]*\\) model \\(near \\|on \\)\\(the \\)\\{0,1\\}/\\1: /; s/ (manufactured solution, t = [0-9.]*)//; s/, Eulerian rotation, t = [0-9.]*)/)/; p}' ".d."/table.md")
call plots_dir."/extent.gp" files 'column("h")'
h_lo = extent_lo; h_hi = extent_hi
set logscale y
set yrange [1e-16:100]
set ytics (1e-16, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1, 100)
set mytics 2
set format y "10^{%L}"
set ylabel "uniform-state defect (round-off ≈ 10^{-14} on lattices)"
set xlabel "particle spacing h"
set key below center vertical font ",9" spacing 1.2 samplen 3
set bmargin 14
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1000,760 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 10in,7.6in font "sans,10"; set output out.".pdf" }
  set title "Uniform-state defect of the boundary models (box, disc: rings or clipped lattice, polygons)\ntheory regime ε = ε_0 (h/h_0)^{0.4}, κ' = ε" font ",10"
  call plots_dir."/log-axis.gp" "x" h_lo h_hi
  set logscale y; set yrange [1e-16:100]
  plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "h":"equilibrium_defect" with linespoints lt i ps 1.2 title label_of(word(dirs,i))
  set output
}
