# Speed against error: the time step's bias under the default model (make speed-error), on
# paired seeds against dt = 1e-6 s, in four panels (Q_s, Phi_E, the impact rate and the energy
# per impact); error bars are the pairs' standard error. The right-most point of each line is
# k/10 with e held at dt = 3.16e-5 s.
load "figures/common.gp"
w = 1100; h = 820
name = "speed_error"; load "figures/output.gp"
f = out."/speed/time_step_bias.dat"
n = system(sprintf("grep -c '^# scene' %s", f)) + 0
scene(i) = system(sprintf("awk '/^# scene/{if (n++ == %d) {sub(/^# scene /, \"\"); print}}' %s", i, f))
set multiplot layout 2, 2 title "The time step's bias under the default (paired seeds against dt = 10^{-6} s; last point: k/10 at 3.16×10^{-5} s)"
set logscale x; set xrange [7e-7:5e-5]; set xlabel "dt (s)"; set key top left font ",9"
set format x "10^{%L}"
set ytics format "%+.0f"
cols = "5 10 20 25"
names = "Q_s|Φ_E|the impact rate|the energy per impact"
name_of(k) = system(sprintf("echo '%s' | cut -d'|' -f%d", names, k))
do for [k=1:4] {
  col = int(word(cols, k))
  set ylabel sprintf("bias of %s (%%)", name_of(k))
  plot for [i=0:n-1] f index i u 1:(100*column(col)):(100*column(col+1)) w yerrorlines t scene(i), \
       0 w l lc rgb "#999999" notitle
}
unset multiplot
