# Fig. 4: Q_s against Theta, one curve per sigma, beside Meyer-Peter-Mueller (Eq. 21)
# with Theta_c = 0.047, the fitted Theta_c and the paper's 0.012 (bedload-fit tables).
load "figures/common.gp"
name = "fig04"; load "figures/output.gp"
f = tables."/qs_vs_theta.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
n = blocks(f)
set title "Fig. 4: mean sediment flux against the Shields number"
set xlabel "{/Symbol Q}"; set ylabel "Q_s (kg m^{-1} s^{-1})"
idx = keep_blocks(f, PAPER_SIGMAS)
tc = system("awk '!/^#/ && NF >= 5 {print $5; exit}' ".tables."/mpm.dat") + 0
set arrow 1 from 0.012, graph 0 to 0.012, graph 1 nohead ls 20
set label 1 "paper {/Symbol Q}_c" at 0.012, graph 0.95 offset 0.5,0 tc rgb "#777777"
set arrow 2 from tc, graph 0 to tc, graph 1 nohead lc rgb "black" dt 3
set label 2 sprintf("our {/Symbol Q}_c = %.3f", tc) at tc, graph 0.88 offset 0.5,0
set arrow 3 from 0.025, graph 0 to 0.025, graph 1 nohead ls 20 dt 4
set label 3 "paper {/Symbol Q}_i" at 0.025, graph 0.81 offset 0.5,0 tc rgb "#777777"
set key top left
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 4:2:3 w yerrorlines ls j t "{/Symbol s} = ".title_of(f, word(idx,j)+0), \
     tables."/mpm.dat" u 1:2 w l lc rgb "black" lw 2 t "MPM, Eq. 21 ({/Symbol Q}_c = 0.047)", \
     tables."/mpm.dat" u 1:3 w l lc rgb "black" dt 3 lw 2 t "MPM with our {/Symbol Q}_c", \
     tables."/mpm.dat" u 1:4 w l ls 20 t "paper: MPM with {/Symbol Q}_c = 0.012 (Sect. 4.1)"
