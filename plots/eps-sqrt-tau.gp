# The ε/√τ study: the distance to the entropy solution (L¹ at t_end) against
# ε/√τ, one curve per time-step schedule τ = τ0 (ε/ε0)^γ, and the same
# against ε.  Reads DIR/errors.csv and DIR/table.md of each study in `dirs`
# (a space-separated list) only; unstable points have no error and are left
# out of the curves (their ε/√τ is marked with a cross at the bottom of the
# panel, labelled in the key).
#   gnuplot -e "dirs='studies/results/eps-sqrt-tau-gamma1 ...'; out='studies/results/eps-sqrt-tau'" plots/eps-sqrt-tau.gp
# writes OUT.png (pngcairo) and OUT.pdf (pdfcairo).
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
files = system("for d in ".dirs."; do printf '%s/errors.csv ' $d; done")
unstable_count = int(system("for d in ".dirs."; do grep -c ',unstable,' $d/errors.csv; done | awk '{s+=$1} END{print s+0}'"))
# A study's name in the key: its schedule, from the title of its table.md
# ("τ = 0.006 (ε/0.06)^2" gives "γ = 2, τ = 0.006 (ε/0.06)^2").
label_of(d) = system("sed -n '1s/^### .*τ = \\([^ ]*\\) (ε\\/\\([0-9.]*\\))^\\([0-9.]*\\).*/γ = \\3:  τ = \\1 (ε\\/\\2)^{\\3}/p' ".d."/table.md")
call plots_dir."/extent.gp" files 'column("L1")'
e_lo = extent_lo; e_hi = extent_hi
call plots_dir."/extent.gp" files 'column("eps_over_sqrt_tau")'
r_lo = extent_lo; r_hi = extent_hi
call plots_dir."/extent.gp" files 'column("eps")'
x_lo = extent_lo; x_hi = extent_hi
# The unstable points' row, below the lowest error (none: no room kept).
mark = unstable_count > 0 ? e_lo / 1.6 : e_lo
set key top left font ",9" spacing 1.1
set ylabel "L¹ distance to the entropy solution at t_{end}"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1200,540 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 12in,5.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,2 title "ε/√τ study: Burgers sonic rarefaction −1 | 1 (periodic, t = 0.4), theory regime ε = 0.06 (h/0.004)^{0.45}, τ = τ_0 (ε/0.06)^γ"
  do for [panel = 1:2] {
    col = panel == 1 ? "eps_over_sqrt_tau" : "eps"
    set xlabel panel == 1 ? "ε/√τ" : "support radius ε"
    call plots_dir."/log-axis.gp" "x" (panel == 1 ? r_lo : x_lo) (panel == 1 ? r_hi : x_hi)
    call plots_dir."/log-axis.gp" "y" mark e_hi
    plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using col:"L1" with linespoints lt i title label_of(word(dirs,i)), \
         for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using col:(strcol("status") eq "unstable" ? mark : 1/0) with points lt i pt 2 ps 2 lw 2 \
           title (i == 1 && unstable_count > 0 ? "unstable (blow-up): no error, drawn at the bottom" : "")
  }
  unset multiplot
  set output
}
