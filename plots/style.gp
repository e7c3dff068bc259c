# The look shared by every plot of plots/: line colours from the Okabe–Ito
# palette without its yellow (safe for the common colour-vision deficiencies,
# and visible on white), each with its own point type and dash so curves stay
# apart in grey print; the palettes of the colour maps.
#   load plots_dir."/style.gp"      (plots_dir = system("dirname ".ARG0))
set linetype 1 lc rgb "#0072B2" lw 1.5 pt 7 dt 1   # blue, filled circle
set linetype 2 lc rgb "#D55E00" lw 1.5 pt 5 dt 1   # vermillion, filled square
set linetype 3 lc rgb "#009E73" lw 1.5 pt 9 dt 1   # bluish green, filled triangle
set linetype 4 lc rgb "#CC79A7" lw 1.5 pt 13 dt 1  # reddish purple, filled diamond
set linetype 5 lc rgb "#E69F00" lw 1.5 pt 6 dt 1   # orange, open circle
set linetype 6 lc rgb "#56B4E9" lw 1.5 pt 4 dt 1   # sky blue, open square
set linetype 7 lc rgb "#000000" lw 1.5 pt 8 dt 1   # black, open triangle
set linetype 8 lc rgb "#666666" lw 1.5 pt 12 dt 1  # grey, open diamond
set linetype 9 lc rgb "#0072B2" lw 1.5 pt 10 dt 2  # the cycle again, dashed, other points
set linetype 10 lc rgb "#D55E00" lw 1.5 pt 11 dt 2
set linetype cycle 10
# The colour maps: sequential (viridis) for data of one sign, diverging
# (blue–white–red) for data that change sign, symmetric about 0 by cbrange.
palette_sequential = "defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')"
palette_diverging = "defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')"
# Reference slopes (line style 20): grey, thin; each script picks a dash.
set style line 20 lc rgb '#555555' lw 1.2
set grid lc rgb "#d0d0d0" dt 3
