# Fig. 3: the sediment flux q_s in 100 ms windows against time (Eq. 17), one run at
# Theta = 0.083, sigma = 0.6, from its series file (bedload run, make fig03).
load "figures/common.gp"
name = "fig03"; load "figures/output.gp"
f = out."/fig03/runs/p0000.series.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
set title "Fig. 3: sediment flux against time, {/Symbol Q} = 0.083, {/Symbol s} = 0.6"
set xlabel "t (s)"; set ylabel "q_s (kg m^{-1} s^{-1})"
set key bottom right
plot f u 1:2 w lp ls 1 pt 7 ps 0.5 t "q_s in 100 ms windows (Eq. 17)"
