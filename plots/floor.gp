# The error floor study: L¹ against h for fixed neighbours and for the theory
# regime, on regular and on jittered particles (one curve per study in
# `dirs`), each named by the title of its table.md less the common prefix.
#   gnuplot -e "dirs='studies/results/floor-fixed-lattice ...'; out='studies/results/floor'" plots/floor.gp
# writes OUT.png (pngcairo) and OUT.pdf (pdfcairo).
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
files = system("for d in ".dirs."; do printf '%s/errors.csv ' $d; done")
dash(i) = i <= 2 ? 1 : 2
label_of(d) = system("sed -n '1s/^### floor study: sin 2πx advection, //p' ".d."/table.md")
call plots_dir."/extent.gp" files 'column("L1")'
e_lo = extent_lo; e_hi = extent_hi
call plots_dir."/extent.gp" files 'column("h")'
h_lo = extent_lo; h_hi = extent_hi
call plots_dir."/extent.gp" files 'column("h_over_eps2")'
q_lo = extent_lo; q_hi = extent_hi
set key below center horizontal maxrows 2 font ",9" spacing 1.1 samplen 3
# One key line per study below the panels (10 studies since the 2D theory ones).
set bmargin 4 + words(dirs)
set ylabel "L¹ error at t_{end}"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1200,640 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 12in,6.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,2 title "Error floor: fixed neighbours vs the theory regime, regular vs jittered particles (sin 2πx advection, t = 0.5)"
  do for [panel = 1:2] {
    col = panel == 1 ? "h" : "h_over_eps2"
    set xlabel panel == 1 ? "particle spacing h" : "h/ε² (the consistency defect on jittered sets)"
    call plots_dir."/log-axis.gp" "x" (panel == 1 ? h_lo : q_lo) (panel == 1 ? h_hi : q_hi)
    call plots_dir."/log-axis.gp" "y" e_lo e_hi
    # The theory regime on the lattice and on jittered particles agree to
    # under 1 %: the curves after the first two are drawn open, larger and
    # dashed, so the ones under them show through.
    plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using col:"L1" with linespoints lt i \
           pt (i <= 2 ? (i == 1 ? 7 : 5) : (i == 3 ? 9 : 12)) ps (i <= 2 ? 1.0 : 1.0 + 0.2 * (i - 2)) dt dash(i) title label_of(word(dirs,i))
  }
  unset multiplot
  set output
}
