load "figures/common.gp"
set output out."/figures/fig04.png"
f = tables."/qs_vs_theta.dat"; n = blocks(f)
set title "Fig. 4: mean sediment flux against the Shields number"
set xlabel "{/Symbol Q}"; set ylabel "Q_s (kg m^{-1} s^{-1})"
idx = keep_blocks(f, PAPER_SIGMAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 4:2:3 w yerrorlines ls j t "{/Symbol s} = ".title_of(f, word(idx,j)+0), \
     tables."/mpm.dat" u 1:2 w l lc rgb "black" lw 2 t "MPM, Eq. 21", \
     tables."/mpm.dat" u 1:3 w l lc rgb "black" dt 2 lw 2 t "MPM with {/Symbol Q}_c"
