load "figures/common.gp"
name = "fig05"; load "figures/output.gp"
f = out."/fig05/runs/p0000.profiles.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
set title "Fig. 5: profiles at {/Symbol Q} = 0.061, {/Symbol s} = 1.6"
set ylabel "z (m)"; set yrange [0:0.4]
set xlabel "velocity (m s^{-1})"; set x2label "solid fraction {/Symbol f}"
set x2tics; set xtics nomirror; set x2range [0:1]
set key top right
# the paper's phi_b = 0.5: no flow where the solid fraction reaches it
set arrow 1 from second 0.5, graph 0 to second 0.5, graph 1 nohead ls 20
set label 1 "paper: {/Symbol f}_b = 0.5" at second 0.51, graph 0.05 tc rgb "#777777"
plot f u 4:1 w l ls 1 t "V_f, fluid", f u 5:1 w lp ls 2 t "pebble v_x", \
     f u 2:1 axes x2y1 w l ls 3 t "{/Symbol f}, pebbles", f u 3:1 axes x2y1 w l ls 4 dt 2 t "{/Symbol f}, roughness"

