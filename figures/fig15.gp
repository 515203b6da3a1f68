load "figures/common.gp"
set output out."/figures/fig15.png"
f = tables."/cover_function.dat"; c = tables."/curves_eq33.dat"; n = blocks(f)
set title "Fig. 15: cover function F (Eq. 32, points) with the exponential tails of Eq. 33 ({/Symbol s} > 1)\nand the static cover C (open symbols)"
set logscale y; set xlabel "{/Symbol s}"; set ylabel "F, C"; set key top right
idx = keep_blocks(f, PAPER_THETAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     for [j=1:words(idx)] f index (word(idx,j)+0) u 1:($4 > 0 ? $4 : 1/0) w p ls j pt 6 notitle
