# Fig. 13: Phi_E against sigma for (a) the roughness densities chi (h_b = 4 cm) and
# (b) the roughness heights h_b (chi = 0.36), from the roughness studies' run tables.
load "figures/common.gp"
w = 1400; h = 600; name = "fig13"; load "figures/output.gp"
f = out."/roughness/tables/runs.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
sel(c, h) = (abs($4 - c) < 1e-6 && abs($5 - h) < 1e-6)
set multiplot layout 1,2 title "Fig. 13: {/Symbol F}_E against {/Symbol s} for (a) roughness densities {/Symbol c} (h_b = 4 cm) and (b) roughness heights h_b ({/Symbol c} = 0.36)"
set xlabel "{/Symbol s}"; set ylabel "{/Symbol F}_E (W m^{-2})"; set key top right
set title "(a)"
chis = "0.08 0.2 0.36 0.52"
plot for [k=1:words(chis)] f u 3:(sel(word(chis,k)+0, 0.04) ? $8 : 1/0):9 w yerrorbars ls k t "{/Symbol c} = ".word(chis,k), \
     for [k=1:words(chis)] f u 3:(sel(word(chis,k)+0, 0.04) ? $8 : 1/0) smooth unique w l ls k notitle
set title "(b)"
hbs = "0.02 0.04 0.06 0.08"
plot for [k=1:words(hbs)] f u 3:(sel(0.36, word(hbs,k)+0) ? $8 : 1/0):9 w yerrorbars ls k t "h_b = ".word(hbs,k)." m", \
     for [k=1:words(hbs)] f u 3:(sel(0.36, word(hbs,k)+0) ? $8 : 1/0) smooth unique w l ls k notitle
unset multiplot
