load "figures/common.gp"
set output out."/figures/fig13.png"
f = out."/roughness/tables/runs.dat"
set title "Fig. 13: {/Symbol F}_E against {/Symbol s} for roughness heights h_b ({/Symbol c} = 0.36)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
hbs = "0.02 0.04 0.06 0.08"
sel(c, h) = (abs($4 - c) < 1e-6 && abs($5 - h) < 1e-6)
plot for [k=1:words(hbs)] f u 3:(sel(0.36, word(hbs,k)+0) ? $8 : 1/0):9 w yerrorbars ls k t "h_b = ".word(hbs,k)." m", \
     for [k=1:words(hbs)] f u 3:(sel(0.36, word(hbs,k)+0) ? $8 : 1/0) smooth unique w l ls k notitle
