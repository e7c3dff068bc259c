# The maximum-principle violation of (75 i) against q = τ_max h/ε², τ_max the
# largest CFL step of the run (errors.csv tau_max), one curve per study in
# `dirs` (the max-principle-* studies).  Left: max_principle_violation, the
# running maximum over the run against [min(u⁰, b), max(u⁰, b)]; right:
# max_principle_step_violation, the largest excess of one step over its own
# bounds [min(uⁿ, bⁿ), max(uⁿ, bⁿ)] — the O(τ h/ε²) remainder of the convex
# decomposition (57)/(58).  Labelled slope-1 lines through each panel's
# first point.  Each curve is named from its study's title.  Reads errors.csv
# and the title line of table.md only.
#   gnuplot -e "dirs='studies/results/max-principle-jittered-cfl ...'; out='studies/results/max-principle'" plots/max-principle.gp
# writes OUT.png (pngcairo) and OUT.pdf (pdfcairo).
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
files = system("for d in ".dirs."; do printf '%s/errors.csv ' $d; done")
# "maximum-principle violation at t = 0.2 along the theory regime: ring
# particles on the unit disc, Eulerian rotation, ghost, jump −0.5 | 1" →
# "ring particles on the unit disc, Eulerian rotation, ghost, jump −0.5 | 1
# (theory regime)"; ", cfl alone:" gives "(CFL swept)".
label_of(d) = system("sed -n '1{s/^### maximum-principle violation at t = [0-9.]*, cfl alone: \\(.*\\)$/\\1 (CFL swept)/; s/^### maximum-principle violation at t = [0-9.]* along the theory regime: \\(.*\\)$/\\1 (theory regime)/; s/^### //; p}' ".d."/table.md")
col_of(d, row, expr) = real(system(sprintf("awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} NR==%d{print %s}' %s/errors.csv", row + 1, expr, d)))
q0 = col_of(word(dirs, 1), 1, '$c["tau_max"]*$c["h_over_eps2"]')
v0 = col_of(word(dirs, 1), 1, '$c["max_principle_violation"]')
s0 = col_of(word(dirs, 1), 1, '$c["max_principle_step_violation"]')
call plots_dir."/extent.gp" files 'column("tau_max") * column("h_over_eps2")'
q_lo = extent_lo; q_hi = extent_hi
call plots_dir."/extent.gp" files 'column("max_principle_violation")'
v_lo = extent_lo; v_hi = extent_hi
call plots_dir."/extent.gp" files 'column("max_principle_step_violation")'
s_lo = extent_lo; s_hi = extent_hi
set key below center vertical font ",9" spacing 1.1 samplen 3
set bmargin 9
set xlabel "q = τ_{max} h/ε²"
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1200,640 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 12in,6.4in font "sans,10"; set output out.".pdf" }
  set multiplot layout 1,2 title "Maximum principle (75 i) outside the proof, against q = τ_{max} h/ε²\n{/*0.85 jittered: periodic box, linear advection of a square wave; rings: unit disc, Eulerian rotation, ghosts or forces}" font ",10"
  do for [panel = 1:2] {
    col = panel == 1 ? "max_principle_violation" : "max_principle_step_violation"
    y0 = panel == 1 ? v0 : s0
    set title (panel == 1 ? "running violation against min/max of u⁰ and b (what runs report)" : "one step's excess over its own bounds") font ",9"
    set ylabel (panel == 1 ? "running violation of (75 i)" : "largest excess of one step")
    call plots_dir."/log-axis.gp" "x" q_lo q_hi
    call plots_dir."/log-axis.gp" "y" (panel == 1 ? v_lo : s_lo) (panel == 1 ? v_hi : s_hi)
    # The slope's name halfway along it (in log q), before it leaves the top.
    y_top = panel == 1 ? v_hi : s_hi
    lx = sqrt(q0 * q_hi) < q0 * y_top / y0 / 1.5 ? sqrt(q0 * q_hi) : q0 * y_top / y0 / 1.5
    set label 1 "slope 1" at lx, y0 * lx / q0 offset 0.5, -0.8 left font ",9" tc rgb "#555555"
    plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using (column("tau_max")*column("h_over_eps2")):col \
           with linespoints lt i title label_of(word(dirs,i)), \
         y0*(x/q0) with lines ls 20 dt 3 title "slope 1"
    unset label 1
  }
  unset multiplot
  set output
}
