load "figures/common.gp"
set output out."/figures/fig09.png"
f = tables."/cover_function.dat"; n = blocks(f)
set title "Fig. 9: static cover fraction against {/Symbol s} (Eq. 18)"
set xlabel "{/Symbol s}"; set ylabel "C"; set yrange [0:*]
plot for [i=0:n-1] f index i u 1:4:5 w yerrorlines ls i+1 t "{/Symbol Q} = ".title_of(f, i)
