load "figures/common.gp"
set output out."/figures/fig14.png"
f = tables."/fig14_cover_models.dat"; d = tables."/cover_function.dat"; n = blocks(f)
set title "Fig. 14: cover function F against {/Symbol s}: ours (points, Eq. 32; lines, Eq. 33)\nand the linear (Eq. 2, dashed) and exponential (Eq. 3, {/Symbol f} = 1, dotted) models"
set xlabel "{/Symbol s}"; set ylabel "F"; set yrange [0:1.5]; set key top right
plot for [i=0:n-1] d index i u 1:2:3 w yerrorbars ls i+1 t "{/Symbol Q} = ".title_of(f, i), \
     for [i=0:n-1] f index i u 1:4 w l ls i+1 notitle, \
     for [i=0:n-1] f index i u 1:2 w l ls i+1 dt 2 notitle, \
     for [i=0:n-1] f index i u 1:3 w l ls i+1 dt 3 notitle
