load "figures/common.gp"
set output out."/figures/fig11.png"
f = tables."/phie_vs_theta.dat"; c = tables."/curves_eq25.dat"; n = blocks(f)
set title "Fig. 11: {/Symbol F}_E against {/Symbol Q} - {/Symbol Q}_c with Eq. 25"
set logscale xy; set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "{/Symbol F}_E (W m^{-2})"
set multiplot
idx = keep_blocks(f, PAPER_SIGMAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol s} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle
unset logscale; set origin 0.55,0.12; set size 0.4,0.38; unset title; set key off
set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "max_{/Symbol s} {/Symbol F}_E"
plot tables."/fig11_max_phie.dat" u 1:2:3 w yerrorbars lc rgb "black", tables."/curves_fig11.dat" u 1:2 w l lc rgb "black"
unset multiplot
