# A stability map (a study with [sweep] regime = "map"): over the grid of its
# two axes, each point's class — bounded (the maximum principle (75 i) kept to
# round-off), violating (it ran to t_end but left the data's bounds: the
# colour is log10 of the largest excess), blown up (|u| > 10 M or the
# quadrature lost) — in three shapes that stay distinct in grey.  Reads
# DIR/errors.csv and DIR/table.md only.
#   gnuplot -e "dir='studies/results/NAME'" plots/stability-map.gp
# writes DIR/stability-map.png (pngcairo) and DIR/stability-map.pdf (pdfcairo).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/stability-map"
plots_dir = system("dirname ".ARG0)
load plots_dir."/style.gp"
set datafile separator ","
set datafile missing ""
f = dir."/errors.csv"
title_line = system("sed -n '1s/^### //p' ".dir."/table.md")
# "stability map: X (x) × Y (y) ...": the axis names.
x_axis = system("sed -n 's/^stability map: \\([^ ]*\\) (x).*/\\1/p' ".dir."/table.md")
y_axis = system("sed -n 's/^stability map: [^ ]* (x) × \\([^ ]*\\) (y).*/\\1/p' ".dir."/table.md")
label(a) = a eq "cfl" ? "CFL number (τ / the bound (46))" : a eq "eps_over_h" ? "ε / h" : a eq "kappa_over_eps" ? "κ'/ε" : \
           a eq "h_over_eps2" ? "h / ε²" : a eq "eps_over_sqrt_tau" ? "ε / √τ (a fixed τ)" : \
           a eq "discretization.jitter" ? "jitter (largest displacement / (h/2))" : \
           a eq "model.advection_parameters.amplitude" ? "advection amplitude A (a = A sin 2πx)" : a[strstrt(a, ".") + 1:]
stats f using (column("map_x")):(column("map_y")) nooutput
# Logarithmic axes where the values span a decade or more and are positive.
log_x = STATS_min_x > 0 && STATS_max_x / STATS_min_x >= 10
log_y = STATS_min_y > 0 && STATS_max_y / STATS_min_y >= 10
x_lo = STATS_min_x; x_hi = STATS_max_x; y_lo = STATS_min_y; y_hi = STATS_max_y
# Ticks at decades or 1–2–5 on logarithmic axes (log-axis.gp).
if (log_x) { call plots_dir."/log-axis.gp" "x" x_lo x_hi } else { dx = (STATS_max_x - STATS_min_x) * 0.08 + 1e-9; set xrange [STATS_min_x - dx:STATS_max_x + dx] }
if (log_y) { call plots_dir."/log-axis.gp" "y" y_lo y_hi } else { dy = (STATS_max_y - STATS_min_y) * 0.08 + 1e-9; set yrange [STATS_min_y - dy:STATS_max_y + dy] }
set xtics nomirror; set ytics nomirror
set grid
# noenhanced: a scene key's underscores are not subscripts.
set xlabel label(x_axis) noenhanced; set ylabel label(y_axis) noenhanced
# Sequential, colour-blind-safe (viridis) for the excess, which is ≥ 0.
eval "set palette ".palette_sequential
moving = system("grep -c '^moving particles:' ".dir."/table.md") + 0
set cblabel (moving ? "log_{10} of the largest excess of ũ over its step's bounds" : "log_{10} of the largest excess over the data's bounds")
set key at screen 0.45, screen 0.035 center horizontal maxrows 1 samplen 1 width 1 font ",9"
set bmargin 6
is(k) = strcol("class") eq k
# The excess the class was judged on (class_excess: of the convex part ũ
# for moving particles); errors.csv from before that column has only the
# excess over the data's bounds, which is the same for fixed particles.
excess_column = system("head -1 ".f." | grep -c class_excess") + 0 ? "class_excess" : "max_principle_violation"
excess(k) = is(k) ? log10(column(excess_column)) : 1/0
at(k) = is(k) ? column("map_y") : 1/0
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 820,620 font "sans,10"; set output out.".png" }
  else { set terminal pdfcairo size 8.2in,6.2in font "sans,10"; set output out.".pdf" }
  set title title_line font ",10"
  plot f using "map_x":(at("violating")):(excess("violating")) with points pt 5 ps 3.2 lc palette title "violating (colour: excess)", \
       f using "map_x":(at("bounded")) with points pt 6 ps 2.6 lw 2 lc "black" title "bounded", \
       f using "map_x":(at("blown-up")) with points pt 2 ps 2.6 lw 2 lc "#d62728" title "blown up", \
       f using "map_x":(at("failed")) with points pt 8 ps 2.6 lc "gray40" title "failed"
  set output
}
