load "figures/common.gp"
set output out."/figures/fig10.png"
f = tables."/phie_vs_sigma.dat"; c = tables."/curves_eq27.dat"; n = blocks(f)
set title "Fig. 10: energy flux to the bedrock against {/Symbol s} with Eq. 27 (dashed: p = 1)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
idx = keep_blocks(f, PAPER_THETAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:3 w l ls j dt 2 notitle
