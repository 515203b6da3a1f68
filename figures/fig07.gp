load "figures/common.gp"
set output out."/figures/fig07.png"
f = tables."/qs_vs_sigma.dat"; c = tables."/curves_eq23.dat"; n = blocks(f)
set title "Fig. 7: Q_s against {/Symbol s} with Eq. 23, Q_t (1 - e^{-{/Symbol s}/{/Symbol s}_0})"
set xlabel "{/Symbol s}"; set ylabel "Q_s (kg m^{-1} s^{-1})"
idx = keep_blocks(f, PAPER_THETAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle
