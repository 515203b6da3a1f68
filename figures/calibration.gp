# Calibration figure: every reading's Q_s(sigma) and Phi_E(sigma), normalised
# (Q_s by its value at sigma = 1, Phi_E by the larger of its values at sigma
# = 0.3 and 0.6, the peak region, as the findings do), against
# the paper's Eq. 23 (sigma0 = 20 (Theta - Theta_c)) and Eq. 27 (Table 2),
# normalised the same way (grey, dashed). Called by make calibration with
#   gnuplot -e "out='out'; readings='default G5000'" figures/calibration.gp
load "figures/common.gp"
if (!exists("readings")) readings = "default"
dat(r) = out."/calibration/dat/".r.".dat"
set terminal pngcairo size 1400,1000 font "DejaVu Sans,12" enhanced
set output out."/figures/calibration.png"
set multiplot layout 2,2 title "Calibration: each reading (colour) against the paper (grey, dashed)"
tc = 0.012
eq23(s, th) = (1 - exp(-s / (20 * (th - tc)))) / (1 - exp(-1 / (20 * (th - tc))))
f27(s, p, g) = s**p * exp(-s / g)
eq27(s, p, g) = f27(s, p, g) / (f27(0.3, p, g) > f27(0.6, p, g) ? f27(0.3, p, g) : f27(0.6, p, g))
set xrange [0:4.2]; set xlabel "{/Symbol s}"; set key top left box opaque font ",10"
# blocks in the .dat: Theta 0.005, 0.015, 0.027, 0.043, 0.061, 0.083 (indices 0..5)
do for [row=1:2] {
  th = row == 1 ? 0.083 : 0.043
  blk = row == 1 ? 5 : 3
  p27 = row == 1 ? 2.00 : 2.77
  g27 = row == 1 ? 0.24 : 0.18
  set title sprintf("Q_s / Q_s({/Symbol s} = 1), {/Symbol Q} = %.3f", th)
  set ylabel "Q_s / Q_s(1)"; unset logscale y; set yrange [0:*]
  plot eq23(x, th) w l lc rgb "#888888" dt 2 lw 3 t "paper, Eq. 23", \
       for [i=1:words(readings)] dat(word(readings,i)) index blk u 2:9 w lp lw 2 t word(readings,i) noenhanced
  set title sprintf("{/Symbol F}_E / max {/Symbol F}_E({/Symbol s} = 0.3, 0.6), {/Symbol Q} = %.3f", th)
  set ylabel "{/Symbol F}_E / max {/Symbol F}_E(0.3, 0.6)"; set logscale y; set yrange [1e-4:10]; set samples 200
  plot eq27(x, p27, g27) w l lc rgb "#888888" dt 2 lw 3 t "paper, Eq. 27", \
       for [i=1:words(readings)] dat(word(readings,i)) index blk u 2:($10 > 0 ? $10 : 1e-4) w lp lw 2 t word(readings,i) noenhanced
}
unset multiplot
