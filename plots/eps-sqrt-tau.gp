# The ε/√τ study: the distance to the entropy solution (L¹ at t_end) against
# ε/√τ, one curve per time-step schedule τ = τ0 (ε/ε0)^γ, and the same
# against ε.  Reads DIR/errors.csv and DIR/table.md of each study in `dirs`
# (a space-separated list) only; unstable points have no error and are left
# out of the curves (their ε/√τ is marked with a cross at error 0.02).
#   gnuplot -e "dirs='studies/results/eps-sqrt-tau-gamma1 ...'; out='studies/results/eps-sqrt-tau'" plots/eps-sqrt-tau.gp
set datafile separator ","
set datafile missing ""
unstable_count = int(system("for d in ".dirs."; do grep -c ',unstable,' $d/errors.csv; done | awk '{s+=$1} END{print s+0}'"))
gamma_of(d) = system("grep -m1 -o 'ε/[0-9.]*)^[0-9.]*' ".d."/table.md | sed 's/.*\\^//'")
set terminal pngcairo size 1200,520 font "sans,10"
set output out.".png"
set multiplot layout 1,2 title "ε/√τ study: Burgers sonic rarefaction -1 | 1 (periodic, t = 0.4), theory regime ε = 0.06 (h/0.004)^{0.45}, τ = τ_0 (ε/0.06)^γ"
set logscale xy
set format x "%g"; set format y "%g"
set grid
set key top left font ",9"
set ylabel "L¹ distance to the entropy solution"
set xlabel "ε/√τ"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "eps_over_sqrt_tau":"L1" with linespoints pt 7 lw 1.5 title "γ = ".gamma_of(word(dirs,i)), \
     for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "eps_over_sqrt_tau":(strcol("status") eq "unstable" ? 0.02 : 1/0) with points pt 2 ps 2 lc i notitle
set xlabel "ε"
plot for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "eps":"L1" with linespoints pt 7 lw 1.5 title "γ = ".gamma_of(word(dirs,i)), \
     for [i=1:words(dirs)] word(dirs,i)."/errors.csv" using "eps":(strcol("status") eq "unstable" ? 0.02 : 1/0) with points pt 2 ps 2 lc i title (i == 1 && unstable_count > 0 ? "unstable (blow-up), drawn at 0.02" : "")
unset multiplot
set output
