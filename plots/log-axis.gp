# A logarithmic axis over [LO, HI] (the data's extent) with a margin and tick
# labels a reader can use: decades when the range spans 2.5 decades or more,
# else the coarsest of 1–2–5, 1–2–3–5, 1–1.5–2–3–5–7, 1–2–3–…–9 and
# 1–1.2–1.5–2–2.5–3–4–…–9 per decade that puts at least three labels inside
# the range (so a range under a
# decade still gets several labels, never 0.0512, 0.102).  Unlabelled minor
# ticks at 1, 2, …, 9 per decade.
#   call plots_dir."/log-axis.gp" "x" LO HI      (AXIS x, y, x2, y2, cb)
la_axis = ARG1
la_lo = ARGV[2] + 0.0; la_hi = ARGV[3] + 0.0
if (!(la_lo > 0) || !(la_hi > 0)) { la_lo = 1e-3; la_hi = 1 }   # nothing positive: any decade range
if (la_hi <= la_lo) { la_lo = la_lo / 1.5; la_hi = la_hi * 1.5 }
# A margin of 6 % of the span in log terms, at least a factor 1.15 each side.
la_m = 0.06 * log10(la_hi / la_lo)
if (la_m < log10(1.15)) { la_m = log10(1.15) }
la_lo = la_lo / 10**la_m; la_hi = la_hi * 10**la_m
eval sprintf("set logscale %s; set %srange [%.10g:%.10g]", la_axis, la_axis, la_lo, la_hi)
la_k0 = floor(log10(la_lo)); la_k1 = ceil(log10(la_hi))
la_sets = "1|1 2 5|1 2 3 5|1 1.5 2 3 5 7|1 2 3 4 5 6 7 8 9|1 1.2 1.5 2 2.5 3 4 5 6 7 8 9"
la_choice = "1 1.2 1.5 2 2.5 3 4 5 6 7 8 9"
do for [la_s = 1:6] {
  la_set = system("echo '".la_sets."' | cut -d'|' -f".la_s)
  la_n = 0
  do for [la_k = la_k0:la_k1] { do for [la_w in la_set] {
    la_v = real(la_w) * 10.0**la_k
    if (la_v >= la_lo && la_v <= la_hi) { la_n = la_n + 1 }
  } }
  if (la_n >= 3 && (la_s > 1 || log10(la_hi / la_lo) >= 2.5)) { la_choice = la_set; break }
}
la_decades = la_choice eq "1"
la_tics = ""
do for [la_k = la_k0:la_k1] { do for [la_m = 1:9] {
  la_v = la_m * 10.0**la_k
  la_major = 0
  do for [la_w in la_choice] { if (abs(real(la_w) - la_m) < 1e-9) { la_major = 1 } }
  la_tics = la_tics.(la_tics eq "" ? "" : ", ").(la_major ? sprintf("%.10g", la_v) : sprintf("\"\" %.10g 1", la_v))
  if (la_m == 1 && la_choice ne "1") {   # the half steps of the finest set
    do for [la_w in "1.2 1.5 2.5"] { if (strstrt(" ".la_choice." ", " ".la_w." ") > 0) { la_tics = la_tics.sprintf(", %.10g", real(la_w) * 10.0**la_k) } }
  }
} }
eval sprintf("set %stics (%s)", la_axis, la_tics)
# Decades as 0.001 … 1000 where that is short, as powers of ten beyond.
eval sprintf("set format %s \"%s\"", la_axis, la_decades && (la_lo < 1e-3 || la_hi > 1e4) ? "10^{%L}" : "%g")
