# Fig. 14: the cover function F against sigma: ours (points, Eq. 32; lines, Eq. 33) and
# the linear (Eq. 2) and exponential (Eq. 3) cover models, one colour per Theta.
load "figures/common.gp"
name = "fig14"; load "figures/output.gp"
f = tables."/fig14_cover_models.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
d = tables."/cover_function.dat"; n = blocks(f)
set title "Fig. 14: cover function F against {/Symbol s}: ours (points, Eq. 32; lines, Eq. 33)\nand the linear (Eq. 2, dashed) and exponential (Eq. 3, {/Symbol f} = 1, dotted) models"
set xlabel "{/Symbol s}"; set ylabel "F"; set yrange [0:1.5]; set key top right
idx = keep_blocks(d, PAPER_THETAS); idf = keep_blocks(f, PAPER_THETAS)
plot for [j=1:words(idx)] d index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol Q} = ".title_of(d, word(idx,j)+0), \
     for [j=1:words(idf)] f index (word(idf,j)+0) u 1:4 w l ls j notitle, \
     for [j=1:words(idf)] f index (word(idf,j)+0) u 1:2 w l ls j dt 2 notitle, \
     for [j=1:words(idf)] f index (word(idf,j)+0) u 1:3 w l ls j dt 3 notitle, \
     1 w l ls 20 t "paper: F = 1 as {/Symbol s} {/Symbol \256} 0 (K = 1)"
