# Fig. 5: profiles at Theta = 0.061, sigma = 1.6: (a) fluid and pebble speeds and the
# solid fraction against z, (b) the shear stress carried by the fluid and the pebbles.
load "figures/common.gp"
w = 1400; h = 640; name = "fig05"; load "figures/output.gp"
f = out."/fig05/runs/p0000.profiles.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
# column 6 (the momentum balance's fluid column) is NaN under the two-region rule
has_column = system(sprintf("awk '!/^#/ && $6 != \"NaN\" && $6 != \"nan\" {n++} END{print n+0}' %s", f)) + 0
set multiplot layout 1,2 title "Fig. 5: profiles at {/Symbol Q} = 0.061, {/Symbol s} = 1.6"
set title "(a) speeds and solid fraction"
set ylabel "z (m)"; set yrange [0:0.4]
set xlabel "velocity (m s^{-1})"; set x2label "solid fraction {/Symbol f}"
set x2tics; set xtics nomirror; set x2range [0:1]
set key top left
# the paper's phi_b = 0.5: no flow where the solid fraction reaches it
set arrow 1 from second 0.5, graph 0 to second 0.5, graph 1 nohead ls 20
set label 1 "paper: {/Symbol f}_b = 0.5" at second 0.51, graph 0.05 tc rgb "#777777"
if (has_column) {
  plot f u 6:1 w l ls 1 t "u, fluid column", f u 4:1 w l ls 6 dt 3 t "fluid speed a pebble feels", \
       f u 5:1 w lp ls 2 t "pebble v_x", \
       f u 2:1 axes x2y1 w l ls 3 t "{/Symbol f}, pebbles", f u 3:1 axes x2y1 w l ls 4 dt 2 t "{/Symbol f}, roughness"
} else {
  plot f u 4:1 w l ls 1 t "V_f, fluid", f u 5:1 w lp ls 2 t "pebble v_x", \
       f u 2:1 axes x2y1 w l ls 3 t "{/Symbol f}, pebbles", f u 3:1 axes x2y1 w l ls 4 dt 2 t "{/Symbol f}, roughness"
}
unset arrow 1; unset label 1; unset x2tics; unset x2label; set xtics mirror
set title "(b) who carries the shear stress"
set xlabel "shear stress / {/Symbol r}_w U*^2"; set xrange [-0.05:1.1]
if (has_column) {
  plot f u 7:1 w l ls 1 t "fluid {/Symbol t}_f", f u 8:1 w l ls 2 t "grains (drag of the slices above)", \
       f u ($7 + $8):1 w l ls 3 dt 2 t "sum (1 in a steady state)"
} else {
  set label 2 "no fluid column under the two-region rule:\nthe log law holds wherever {/Symbol f} < {/Symbol f}_b\n(flow.feedback = momentum_balance draws it)" \
      at graph 0.5, graph 0.5 center
  plot 1/0 notitle
}
unset multiplot
