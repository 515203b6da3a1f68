load "figures/common.gp"
set output out."/figures/fig12.png"
f = out."/roughness/tables/runs.dat"
set title "Fig. 12: {/Symbol F}_E against {/Symbol s} for roughness densities {/Symbol c} (h_b = 4 cm)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
chis = "0.08 0.2 0.36 0.52"
sel(c, h) = (abs($4 - c) < 1e-6 && abs($5 - h) < 1e-6)
plot for [k=1:words(chis)] f u 3:(sel(word(chis,k)+0, 0.04) ? $8 : 1/0):9 w yerrorbars ls k t "{/Symbol c} = ".word(chis,k), \
     for [k=1:words(chis)] f u 3:(sel(word(chis,k)+0, 0.04) ? $8 : 1/0) smooth unique w l ls k notitle
