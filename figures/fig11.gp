# Fig. 11: Phi_E against Theta - Theta_c on log axes with the Eq. 25 power laws, one
# curve per sigma; inset: the largest Phi_E over sigma and its zero Theta_i.
load "figures/common.gp"
name = "fig11"; load "figures/output.gp"
f = tables."/phie_vs_theta.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
c = tables."/curves_eq25.dat"; n = blocks(f)
set title "Fig. 11: {/Symbol F}_E against {/Symbol Q} - {/Symbol Q}_c with Eq. 25"
set logscale xy; set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "{/Symbol F}_E (W m^{-2})"
set multiplot
idx = keep_blocks(f, PAPER_SIGMAS)
# Eq. 34: the incision rate I = Phi_E / eps_v on the right axis (m/yr)
# (gnuplot cannot link a logarithmic axis: fix both ranges from the data instead)
stats f u ($2 > 0 ? $2 : 1/0) nooutput
ylo = STATS_min / 2; yhi = STATS_max * 2
set yrange [ylo:yhi]; set y2range [ylo * INCISION_PER_PHI : yhi * INCISION_PER_PHI]
set y2tics; set logscale y2; set y2label "incision rate I (m yr^{-1}), Eq. 34"
set format y "10^{%L}"; set format y2 "10^{%L}"; set key top left
set ytics nomirror
set arrow 1 from 0.025 - 0.012, graph 0 to 0.025 - 0.012, graph 1 nohead ls 20
set label 1 "paper {/Symbol Q}_i - {/Symbol Q}_c" at 0.013, graph 0.05 offset 0.5,0 tc rgb "#777777"
plot for [j=1:words(idx)] f index (word(idx,j)+0) u 1:2:3 w yerrorbars ls j t "{/Symbol s} = ".title_of(f, word(idx,j)+0), \
     for [j=1:words(idx)] c index (word(idx,j)+0) u 1:2 w l ls j notitle, \
     "+" u (0.049):(40) w p pt 3 ps 2.5 lc rgb "#777777" t "paper, Sect. 4.3: 40 W m^{-2} at {/Symbol s} 0.6"
unset y2tics; unset y2label; unset logscale y2; unset arrow 1; unset label 1; set autoscale y
set format y "%g"
unset logscale; set origin 0.55,0.12; set size 0.4,0.38; unset title; set key off
set xlabel "{/Symbol Q} - {/Symbol Q}_c"; set ylabel "max_{/Symbol s} {/Symbol F}_E"
plot tables."/fig11_max_phie.dat" u 1:2:3 w yerrorbars lc rgb "black", tables."/curves_fig11.dat" u 1:2 w l lc rgb "black"
unset multiplot
