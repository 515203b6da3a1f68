# Shared look of every figure. Scripts are called as
#   gnuplot -e "out='out'" figures/figNN.gp
# and read tables from out/<study>/tables (written by bedload-fit).
if (!exists("out")) out = "out"
if (!exists("tables")) tables = out."/paper/tables"
set terminal pngcairo size 960,680 font "DejaVu Sans,12" enhanced
set grid lc rgb "#dddddd"
set key top left box opaque
set style line 1 lc rgb "#1b9e77" pt 7 lw 2
set style line 2 lc rgb "#d95f02" pt 5 lw 2
set style line 3 lc rgb "#7570b3" pt 9 lw 2
set style line 4 lc rgb "#e7298a" pt 11 lw 2
set style line 5 lc rgb "#66a61e" pt 13 lw 2
set style line 6 lc rgb "#e6ab02" pt 3 lw 2
set style increment user
# number of data blocks in a table (blocks separated by two blank lines)
blocks(f) = system(sprintf("awk '/^# .*(sigma|theta) = /{n++} END{print n+0}' %s", f)) + 0
title_of(f, i) = system(sprintf("awk '/^# .*(sigma|theta) = /{if (n++ == %d) {sub(/^# .*(sigma|theta) = /, \"\"); print}}' %s", i, f))
# indices (from 0) of the blocks whose value is one of `values` (e.g. the paper's four Theta)
keep_blocks(f, values) = system(sprintf("awk -v keep=' %s ' '/^# .*(sigma|theta) = /{v=$0; sub(/^# .*(sigma|theta) = /, \"\", v); if (index(keep, \" \" v \" \")) printf \"%%d \", n; n++}' %s", values, f))
PAPER_THETAS = "0.027 0.043 0.061 0.083"
PAPER_SIGMAS = "0.3 0.6 1 2"
