# Fig. 9: the static cover fraction C against sigma (Eq. 18), one curve per Theta
# (bedload-fit tables).
load "figures/common.gp"
name = "fig09"; load "figures/output.gp"
f = tables."/cover_function.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
n = blocks(f)
set title "Fig. 9: static cover fraction against {/Symbol s} (Eq. 18)"
set xlabel "{/Symbol s}"; set ylabel "C"; set yrange [0:*]
idx = keep_blocks(f, PAPER_THETAS)
set key top left
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:4:5 w yerrorlines ls j t "{/Symbol Q} = ".title_of(f, word(idx,j)+0), \
     [0:4] '+' u 1:($1 < 1 ? $1 : 1) w l ls 20 t "paper: C = {/Symbol s} at rest (below {/Symbol Q}_c), complete cover C = 1 by {/Symbol s} = 4"
