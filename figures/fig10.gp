load "figures/common.gp"
set output out."/figures/fig10.png"
f = tables."/phie_vs_sigma.dat"; c = tables."/curves_eq27.dat"; n = blocks(f)
set title "Fig. 10: energy flux to the bedrock against {/Symbol s} with Eq. 27 (dashed: p = 1)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
plot for [i=0:n-1] f index i u 1:2:3 w yerrorbars ls i+1 t "{/Symbol Q} = ".title_of(f, i), \
     for [i=0:n-1] c index i u 1:2 w l ls i+1 notitle, \
     for [i=0:n-1] c index i u 1:3 w l ls i+1 dt 2 notitle
