# The compression study: L¹ against h and against CPU seconds for a fixed ε
# and for the symmetric variable ε (Remark 3.1), along fixed neighbours and
# the theory regime, on jittered particles moved by a = 0.75 sin 2πx (one
# curve per study in `dirs`, named by the title of its table.md less the
# common prefix).
#   gnuplot -e "dirs='studies/results/compression-fixed-jittered ...'; out='studies/results/compression'" plots/compression.gp
# writes OUT.png (pngcairo) and OUT.pdf (pdfcairo).
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
files = system("for d in ".dirs."; do printf '%s/errors.csv ' $d; done")
dash(i) = i <= 2 ? 1 : 2
point(i) = i == 1 ? 7 : (i == 2 ? 5 : (i == 3 ? 9 : 13))
label_of(d) = system("sed -n '1s/^### compression study: a = 0.75 sin 2πx, V = 1, jittered particles, //p' ".d."/table.md")
call plots_dir."/extent.gp" files 'column("L1")'
e_lo = extent_lo; e_hi = extent_hi
call plots_dir."/extent.gp" files 'column("h")'
h_lo = extent_lo; h_hi = extent_hi
call plots_dir."/extent.gp" files 'column("cpu_seconds")'
c_lo = extent_lo; c_hi = extent_hi
set key below center horizontal maxrows 2 font ",9" spacing 1.1 samplen 3
set bmargin 4 + words(dirs)
set ylabel "L¹ error at t_{end}"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1200,640 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 12in,6.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,2 title "Compressive advection (weights ×10.5 and ×1/10.5 by t = 0.5): fixed ε vs the symmetric variable ε, jittered particles"
  do for [panel = 1:2] {
    col = panel == 1 ? "h" : "cpu_seconds"
    set xlabel panel == 1 ? "particle spacing h" : "CPU seconds of the point"
    call plots_dir."/log-axis.gp" "x" (panel == 1 ? h_lo : c_lo) (panel == 1 ? h_hi : c_hi)
    call plots_dir."/log-axis.gp" "y" e_lo e_hi
    plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using col:"L1" with linespoints lt i \
           pt point(i) ps 1.2 dt dash(i) title label_of(word(dirs,i))
  }
  unset multiplot
  set output
}
