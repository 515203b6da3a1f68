load "figures/common.gp"
set output out."/figures/fig15.png"
f = tables."/cover_function.dat"; c = tables."/curves_eq33.dat"; n = blocks(f)
set title "Fig. 15: cover function F (Eq. 32, points) with the exponential tails of Eq. 33 ({/Symbol s} > 1)\nand the static cover C (open symbols)"
set logscale y; set xlabel "{/Symbol s}"; set ylabel "F, C"; set key top right
plot for [i=0:n-1] f index i u 1:2:3 w yerrorbars ls i+1 t "{/Symbol Q} = ".title_of(f, i), \
     for [i=0:n-1] c index i u 1:2 w l ls i+1 notitle, \
     for [i=0:n-1] f index i u 1:($4 > 0 ? $4 : 1/0) w p ls i+1 pt 6 notitle
