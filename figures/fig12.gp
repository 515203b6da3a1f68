# Fig. 12: two roughness densities seen from above (chi = 0.08 and 0.52), drawn
# from the roughness spheres of two roughness_chi runs (bedload frame --bedrock,
# written by make fig12). Flow along x, from left to right.
load "figures/common.gp"
w = 1200; h = 520; name = "fig12"; load "figures/output.gp"
R = 0.05
unset key; set grid
set multiplot layout 1,2 title "Fig. 12: bedrock roughness seen from above (glued spheres of radius R = 5 cm)"
do for [c in "0.08 0.52"] {
  f = out."/figures/data/fig12_bedrock_chi".c.".dat"
  set title "{/Symbol c} = ".c
  set xlabel "x (m)"; set ylabel "y (m)"
  set size ratio -1
  set xrange [0:2]; set yrange [0:1]
  if (system("test -s ".f." && echo 1 || echo 0") + 0) {
    unset label 1
    plot f u 1:2:(R) w circles fs solid 0.7 border lc rgb "#333333" lc rgb "#999999"
  } else {
    set label 1 "NO DATA: ".f." missing" at 1,0.5 center tc rgb "red"
    plot 2 notitle
  }
}
unset multiplot
