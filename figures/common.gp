# Shared look of every figure. Scripts are called as
#   gnuplot -e "out='out'" figures/figNN.gp
# and read tables from out/<study>/tables (written by bedload-fit).
if (!exists("out")) out = "out"
if (!exists("tables")) tables = out."/paper/tables"
# (terminal and output: figures/output.gp)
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
# The paper's numbers, drawn the same way on every figure: grey, dashed.
set style line 20 lc rgb "#777777" dt 2 lw 2
PAPER = "ls 20"
# Table 2 (Eq. 27) and Table 3 (Eq. 33), by Theta - Theta_c = 0.015, 0.031, 0.049, 0.071
# (Theta = 0.027, 0.043, 0.061, 0.083 with the paper's Theta_c = 0.012)
T2_P = "2.11 2.77 2.70 2.00"; T2_G = "0.21 0.18 0.19 0.24"
T3_PHI = "2.86 4.65 6.32 8.43"
PAPER_EXCESS = "0.015 0.031 0.049 0.071"
# Eq. 34: incision rate per unit Phi_E, m/yr per W/m^2 (eps_v = k_v sigma_T^2 / (2 Y) = 4.9e8 J/m^3)
INCISION_PER_PHI = 3.15576e7 / 4.9e8
# PDF beside each PNG: scripts call this with the PNG name; make runs each script twice
if (!exists("pdf")) pdf = 0
# position (1-4) of a Theta among the paper's four (0: not one of them)
paper_k(v) = abs(v - 0.027) < 1e-6 ? 1 : abs(v - 0.043) < 1e-6 ? 2 : abs(v - 0.061) < 1e-6 ? 3 : abs(v - 0.083) < 1e-6 ? 4 : 0
# the largest value of column c in block b (numbered from 0 as `index` does) of table f
block_max(f, b, c) = system(sprintf("awk -v b=%d -v c=%d '/^# .*(sigma|theta) = /{n++} !/^#/ && NF>=c && n-1==b && $c==$c+0 && (m==\"\" || $c>m) {m=$c} END{print m+0}' %s", b, c, f)) + 0
# column c of the row of block b whose first column is within 0.01 of x (0 if none; sigma is
# the realised one, e.g. 1.0014 for a nominal 1)
block_at(f, b, x, c) = system(sprintf("awk -v b=%d -v x=%g -v c=%d '/^# .*(sigma|theta) = /{n++} !/^#/ && n-1==b && ($1-x)^2 < 1e-4 {v=$c; found=1; exit} END{print (found ? v : 0)}' %s", b, x, c, f)) + 0
# 1 when the file exists and is not empty
file_ok(f) = system("test -s '".f."' && echo 1 || echo 0") + 0
