# Fig. 6: Q_s against Theta - Theta_c on log axes with the Eq. 22 power laws, one
# curve per sigma; inset: the exponent n against sigma (bedload-fit tables).
load "figures/common.gp"
name = "fig06"; load "figures/output.gp"
f = tables."/qs_vs_theta.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
c = tables."/curves_eq22.dat"; n = blocks(f)
set title "Fig. 6: Q_s against {/Symbol Q} - {/Symbol Q}_c with the power laws of Eq. 22"
set logscale xy; set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "Q_s (kg m^{-1} s^{-1})"
set multiplot
idx = keep_blocks(f, PAPER_SIGMAS)
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol s} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle
unset logscale; set origin 0.55,0.12; set size 0.4,0.38; unset title; set key off
set xlabel "{/Symbol s}"; set ylabel "n"
plot tables."/eq22_n_of_sigma.dat" u 1:4:5 w yerrorlines lc rgb "black"
unset multiplot
