# Fig. 1: a snapshot of the scene, drawn from the engine's HDF5 output
# (bedload frame RUN.h5 and --bedrock, written by make fig01): pebbles coloured
# by their downstream velocity v_x over the grey roughness spheres, seen from
# the side (x, z) and from above (x, y).
load "figures/common.gp"
w = 1200; h = 900; name = "fig01"; load "figures/output.gp"
peb = out."/figures/data/fig01_pebbles.dat"
bed = out."/figures/data/fig01_bedrock.dat"
have = system("test -s ".peb." && test -s ".bed." && echo 1 || echo 0") + 0
R = 0.05
if (!have) {
  set title "Fig. 1: snapshot: NO DATA (".peb." missing: make fig01 runs the fig05 study first)"
  unset key; set xrange [0:1]; set yrange [0:1]
  set label 1 "no snapshot data came out" at 0.5,0.5 center font ",20" tc rgb "red"
  plot 2 notitle
  exit
}
info = system("sed -n 1p ".peb." | sed 's/^# //'")
set palette defined (0 "#2c7bb6", 0.5 "#ffffbf", 1 "#d7191c")
set cblabel "v_x (m s^{-1})"
unset key; set grid
set multiplot layout 2,1 title "Fig. 1: snapshot (".info.")" font ",11"
set title "side view (x, z)"
set xlabel "x (m)"; set ylabel "z (m)"
set size ratio -1
set xrange [0:2]; set yrange [-0.05:*]
plot bed u 1:3:(R) w circles fs solid 0.6 noborder lc rgb "#888888", \
     peb u 1:3:(R):4 w circles fs solid 0.9 border lc rgb "#444444" lc palette
set title "from above (x, y); flow from left to right"
set xlabel "x (m)"; set ylabel "y (m)"
set xrange [0:2]; set yrange [0:1]
plot bed u 1:2:(R) w circles fs solid 0.6 noborder lc rgb "#888888", \
     peb u 1:2:(R):4 w circles fs solid 0.9 lc palette
unset multiplot
